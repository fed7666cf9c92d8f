#include "core/odometry/run_outputs.hpp"

#include <cerrno>
#include <cstring>
#include <map>
#include <numeric>

#include "core/eval/statistics.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/odometry/frame_health.hpp"
#include "core/types/error.hpp"
#include "core/version.hpp"

namespace canyon {
namespace {

// The member initialisers of RunWriter open the files; the folder must exist before the first one.
const std::filesystem::path& created(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output directory " + dir.string() + ": " + ec.message());
  std::filesystem::remove(dir / "summary.json", ec);
  if (ec) throw InputError("cannot remove the old " + (dir / "summary.json").string() + ": " + ec.message());
  return dir;
}

std::string frames_csv_header() {
  std::string h = "frame,stamp,raw_points,points";
  for (const char* s : kStageNames) h += std::string(",") + s + "_ms";
  return h + ",iterations,inliers,error,converged,min_eig_rotation,min_eig_translation,keyframe,stop" +
         ",sharp,less_sharp,flat,less_flat,odometry_stop,verdict,verdict_reason" +
         ",recovery_hypotheses,recovery_ms,recovery_from,remapped_directions\n";
}

// CSV's quoting (RFC 4180) for a cell that holds a comma or a quote, such as some stop reasons.
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string frames_csv_row(const FrameResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%zu,%.9f,%zu,%zu", r.index, r.stamp, r.raw_points, r.points);
  std::string row = buf;
  for (int s = 0; s < int(kStageNames.size()); ++s) {
    std::snprintf(buf, sizeof buf, ",%.4f", stage_value(r.times, s));
    row += buf;
  }
  const RegistrationResult& g = r.registration;
  std::snprintf(buf, sizeof buf, ",%d,%zu,%.9g,%d,%.9g,%.9g,%d,", g.iterations, g.inliers, g.error, g.converged ? 1 : 0,
                g.min_eigenvalue_rotation, g.min_eigenvalue_translation, r.keyframe ? 1 : 0);
  row += buf + (g.stop.empty() ? "-" : csv_cell(g.stop));
  const FeatureCounts& f = r.features;
  std::snprintf(buf, sizeof buf, ",%zu,%zu,%zu,%zu,", f.sharp, f.less_sharp, f.flat, f.less_flat);
  row += buf + (r.odometry_stop.empty() ? "-" : csv_cell(r.odometry_stop));
  row += std::string(",") + verdict_name(r.health.verdict) + "," +
         (r.health.reason.empty() ? "-" : csv_cell(r.health.reason));
  std::snprintf(buf, sizeof buf, ",%d,%.4f,", r.recovery.hypotheses, r.recovery.ms);
  row += buf + (r.recovery.hypothesis.empty() ? "-" : csv_cell(r.recovery.hypothesis));
  return row + "," + std::to_string(g.remapped_directions) + "\n";
}

}  // namespace

nlohmann::json timing_summary(const std::vector<FrameResult>& frames) {
  nlohmann::json out = nlohmann::json::object();
  if (frames.empty()) return out;
  for (int s = 0; s < int(kStageNames.size()); ++s) {
    std::vector<double> v;
    v.reserve(frames.size());
    for (const auto& f : frames) v.push_back(stage_value(f.times, s));
    out[kStageNames[s]] = {{"mean", eval::mean(v)},
                           {"median", eval::median(v)},
                           {"min", eval::min(v)},
                           {"max", eval::max(v)},
                           {"p99", eval::percentile(v, 99.0)},
                           {"outliers", eval::tukey_outliers(v).count()}};
  }
  return out;
}

nlohmann::json make_summary(const RunDescription& d, const SequenceRun& run, const RunAccuracy& accuracy) {
  nlohmann::json j;
  j["canyon"] = {{"version", version()}, {"git_revision", git_revision()}};
  j["sequence"] = d.sequence;
  j["backend"] = d.backend;
  j["threads"] = d.threads;
  j["parameters"] = to_json(d.params);
  j["frames"] = run.frames.size();
  j["skipped_frames"] = nlohmann::json::array();
  for (const SkippedFrame& s : run.skipped) {
    j["skipped_frames"].push_back({{"index", s.index}, {"frame", s.frame}, {"reason", s.reason}});
  }
  j["dropped_points"] = run.dropped_points;
  j["wall_seconds"] = run.wall_seconds;
  j["frames_per_second"] = run.wall_seconds > 0 ? run.frames.size() / run.wall_seconds : 0.0;
  j["time_ms"] = timing_summary(run.frames);
  std::size_t unconverged = 0;  // the first frame has nothing to register to
  for (std::size_t k = 1; k < run.frames.size(); ++k) unconverged += run.frames[k].registration.converged ? 0 : 1;
  j["unconverged_frames"] = unconverged;
  std::map<std::string, std::size_t> verdicts{{"ok", 0}, {"degenerate", 0}, {"recovered", 0}, {"failed", 0}};
  for (const FrameResult& f : run.frames) ++verdicts[verdict_name(f.health.verdict)];
  j["verdicts"] = verdicts;
  std::vector<double> recovery_ms;
  for (const FrameResult& f : run.frames) {
    if (f.recovery.hypotheses > 0) recovery_ms.push_back(f.recovery.ms);
  }
  j["recovery"] = {{"frames", recovery_ms.size()}, {"recovered", verdicts["recovered"]},
                   {"total_ms", std::accumulate(recovery_ms.begin(), recovery_ms.end(), 0.0)},
                   {"median_ms", recovery_ms.empty() ? 0.0 : eval::median(recovery_ms)}};
  const nlohmann::json a = to_json(accuracy);
  if (!a.is_null()) j["accuracy"] = a;
  return j;
}

RunWriter::File::File(const std::filesystem::path& dir, const char* name)
    : path_(dir / name), file_(std::fopen(path_.string().c_str(), "w"), &std::fclose) {
  if (!file_) {
    const char* why = std::strerror(errno);
    throw InputError("output directory " + dir.string() + ": cannot write " + name + ": " + why);
  }
}

void RunWriter::File::write(const std::string& text) {
  if (std::fputs(text.c_str(), file_.get()) == EOF || std::fflush(file_.get()) != 0) fail();
}

void RunWriter::File::close() {
  if (std::fclose(file_.release()) != 0) fail();
}

void RunWriter::File::fail() const {
  const char* why = std::strerror(errno);
  throw InputError("cannot write " + path_.string() + ": " + why);
}

RunWriter::RunWriter(const std::filesystem::path& dir)
    : dir_(dir), kitti_(created(dir), "poses_kitti.txt"), tum_(dir, "poses_tum.txt"), frames_(dir, "frames.csv") {
  frames_.write(frames_csv_header());
}

void RunWriter::add(const FrameResult& frame) {
  kitti_.write(trajectory_line(frame.T_world_frame, frame.stamp, TrajectoryFormat::kKitti));
  tum_.write(trajectory_line(frame.T_world_frame, frame.stamp, TrajectoryFormat::kTum));
  frames_.write(frames_csv_row(frame));
}

void RunWriter::finish(const nlohmann::json& summary) {
  kitti_.close();
  tum_.close();
  frames_.close();
  File file(dir_, "summary.json");
  file.write(summary.dump(2) + "\n");
  file.close();
}

void write_run_outputs(const std::filesystem::path& dir, const RunDescription& d, const SequenceRun& run,
                       const RunAccuracy& accuracy) {
  RunWriter writer(dir);
  for (const FrameResult& frame : run.frames) writer.add(frame);
  writer.finish(make_summary(d, run, accuracy));
}

}  // namespace canyon
