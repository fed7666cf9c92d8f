#include "core/io/recording.hpp"

#include <cctype>
#include <functional>

#include "core/io/detail/cloud_assembly.hpp"
#include "core/io/detail/file_bytes.hpp"
#include "core/io/recordings/recording_formats.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

struct Format {
  std::function<bool(const fs::path&)> matches;
  std::function<std::unique_ptr<Recording>(const fs::path&, const RecordingOptions&)> open;
  std::function<RecordingSummary(const fs::path&)> inspect;
};

const std::vector<Format>& formats() {
  static const std::vector<Format> table = {
      {[](const fs::path& p) { return lower_extension(p) == ".bag"; }, io_detail::open_ros1_bag,
       io_detail::inspect_ros1_bag},
      {[](const fs::path& p) { return lower_extension(p) == ".pcap"; }, io_detail::open_velodyne_pcap,
       io_detail::inspect_velodyne_pcap},
      {[](const fs::path& p) { return lower_extension(p) == ".mcap"; }, io_detail::open_mcap, io_detail::inspect_mcap},
      {[](const fs::path& p) { return lower_extension(p) == ".db3" || io_detail::is_rosbag2_directory(p); },
       io_detail::open_rosbag2, io_detail::inspect_rosbag2},
  };
  return table;
}

const Format* format_of(const fs::path& path) {
  for (const Format& f : formats()) {
    if (f.matches(path)) return &f;
  }
  return nullptr;
}

const Format& require_format(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) io_detail::throw_file_error(path, "no such file or directory");
  const Format* f = format_of(path);
  if (f == nullptr) io_detail::throw_file_error(path, "not a recording canyon reads (.bag, .mcap, .db3, .pcap)");
  return *f;
}

}  // namespace

PointCloud Recording::read(std::size_t i, ScanReadReport* report) const {
  if (i >= size()) {
    io_detail::throw_file_error(path_, "no frame " + std::to_string(i) + ": the recording holds " + std::to_string(size()));
  }
  ScanReadReport local;
  PointCloud cloud;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cloud = read_frame(i, local);
  }
  local.points_in_file = cloud.size();
  io_detail::drop_unusable_points(cloud, local);
  if (report != nullptr) *report = local;
  return cloud;
}

bool is_recording(const fs::path& path) { return format_of(path) != nullptr; }

std::unique_ptr<Recording> open_recording(const fs::path& path, const RecordingOptions& options) {
  return require_format(path).open(path, options);
}

RecordingSummary inspect_recording(const fs::path& path) { return require_format(path).inspect(path); }

}  // namespace canyon
