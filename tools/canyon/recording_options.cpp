#include "tools/canyon/recording_options.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "tools/canyon/progress.hpp"

namespace canyon::cli {

void add_recording_options(CLI::App& app, RecordingOptions& options) {
  app.add_option("--topic", options.topic, "bags: the PointCloud2 topic to read (default: the only one)");
  app.add_flag("--record-stamps", options.record_stamps,
               "bags: stamp scans with the time the bag recorded them, not their header stamp");
  app.add_option("--velodyne-model", options.velodyne_model, "pcaps: hdl32e, vlp16 or vlp32c (default: from the data)")
      ->check(CLI::IsMember({"hdl32e", "vlp16", "vlp32c"}));
  app.add_option("--cut-azimuth", options.cut_azimuth_deg,
                 "pcaps: degrees where one rotation ends and the next begins (default 0: where the azimuth wraps)")
      ->check(CLI::Range(0.0, 360.0));
}

void show_index_progress(RecordingOptions& options, const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  auto progress = std::make_shared<std::unique_ptr<Progress>>();
  options.on_index = [start, progress, what](std::size_t done, std::size_t total) {
    if (!*progress && std::chrono::steady_clock::now() - start > std::chrono::milliseconds(500)) {
      *progress = std::make_unique<Progress>(what, total, "messages");
    }
    if (!*progress) return;
    (*progress)->update(done);
    if (done == total) (*progress)->finish();
  };
}

void print_recording_warnings(const Recording& recording, const char* command) {
  for (const std::string& w : recording.warnings()) std::fprintf(stderr, "canyon %s: warning: %s\n", command, w.c_str());
}

}  // namespace canyon::cli
