// canyon inspect PATH: what a recording or a sequence directory holds (topics, types, counts, fields, time
// span, rate), so a user sees why a run would fail before it runs.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/io/recording.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "tools/canyon/commands.hpp"

namespace canyon::cli {
namespace {

struct InspectOptions {
  std::string path;
  bool json = false;
};

double rate_of(const TopicSummary& t) {
  const double span = t.last_stamp - t.first_stamp;
  return t.messages > 1 && span > 0.0 ? double(t.messages - 1) / span : 0.0;
}

// A directory of scans described in the recording's terms: one "topic", its first scan's attributes as fields.
RecordingSummary summarise_directory(const std::string& path) {
  const Sequence seq = open_sequence(path);
  ScanReadReport report;
  const PointCloud first = seq.read(0, &report);
  std::string fields = "x y z";
  if (first.has_intensity()) fields += " intensity";
  if (first.has_ring()) fields += " ring";
  if (first.has_time()) fields += " time";
  if (first.has_label()) fields += " label";
  if (first.has_moving()) fields += " moving";
  RecordingSummary s;
  s.format = "directory of " + seq.scans[0].extension().string() + " scans (stamps from " + seq.stamp_source + ")";
  s.topics.push_back({"scans", seq.scans[0].extension().string(), seq.size(), seq.stamps.front(), seq.stamps.back(),
                      fields, report.points_in_file});
  if (seq.ground_truth) s.notes.push_back("ground truth: " + std::to_string(seq.ground_truth->size()) + " poses");
  return s;
}

nlohmann::json to_json(const std::string& path, const RecordingSummary& s) {
  nlohmann::json j = {{"path", path}, {"format", s.format}, {"bytes", s.bytes}, {"notes", s.notes}};
  j["topics"] = nlohmann::json::array();
  for (const TopicSummary& t : s.topics) {
    j["topics"].push_back({{"name", t.name},
                           {"type", t.type},
                           {"messages", t.messages},
                           {"first_stamp", t.first_stamp},
                           {"last_stamp", t.last_stamp},
                           {"rate_hz", rate_of(t)},
                           {"fields", t.fields},
                           {"points_first", t.points_first}});
  }
  return j;
}

void print(const std::string& path, const RecordingSummary& s, const char* unit) {
  std::printf("%s: %s", path.c_str(), s.format.c_str());
  if (s.bytes > 0) std::printf(", %.1f MB", double(s.bytes) / 1e6);
  std::printf("\n");
  for (const TopicSummary& t : s.topics) {
    std::printf("  %s  %s\n    %zu %s over %.3f s (%.3f .. %.3f)", t.name.c_str(), t.type.c_str(), t.messages, unit,
                t.last_stamp - t.first_stamp, t.first_stamp, t.last_stamp);
    if (rate_of(t) > 0.0) std::printf(", %.2f Hz", rate_of(t));
    std::printf("\n");
    if (t.points_first > 0) std::printf("    the first: %zu points, fields %s\n", t.points_first, t.fields.c_str());
  }
  for (const std::string& n : s.notes) std::printf("  note: %s\n", n.c_str());
}

int run(const InspectOptions& o) {
  const bool recording = is_recording(o.path);
  const RecordingSummary s = recording ? inspect_recording(o.path) : summarise_directory(o.path);
  if (o.json) {
    std::printf("%s\n", to_json(o.path, s).dump(2).c_str());
  } else {
    const bool packets = s.format.rfind("Velodyne", 0) == 0;  // a pcap's frames are rotations, not messages
    print(o.path, s, !recording ? "scans" : packets ? "rotations" : "messages");
  }
  return 0;
}

}  // namespace

Command add_inspect_command(CLI::App& app) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* sub = app.add_subcommand("inspect", "what a recording (bag, MCAP, pcap) or a scan directory holds");
  sub->add_option("path", o->path, "a .bag, .mcap, .db3, rosbag2 directory, .pcap, or a directory of scans")->required();
  sub->add_flag("--json", o->json, "print JSON");
  return [o] { return run(*o); };
}

}  // namespace canyon::cli
