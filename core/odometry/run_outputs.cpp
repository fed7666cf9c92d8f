#include "core/odometry/run_outputs.hpp"

#include <cstdio>
#include <fstream>
#include <memory>

#include "core/eval/statistics.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"
#include "core/version.hpp"

namespace canyon {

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

void write_frames_csv(const std::filesystem::path& path, const std::vector<FrameResult>& frames) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.string().c_str(), "w"), &std::fclose);
  if (!f) throw InputError("cannot write " + path.string());
  std::fprintf(f.get(), "frame,stamp,raw_points,points");
  for (const char* s : kStageNames) std::fprintf(f.get(), ",%s_ms", s);
  std::fprintf(f.get(), ",iterations,inliers,error,converged,min_eig_rotation,min_eig_translation,keyframe,stop\n");
  for (const auto& r : frames) {
    std::fprintf(f.get(), "%zu,%.9f,%zu,%zu", r.index, r.stamp, r.raw_points, r.points);
    for (int s = 0; s < int(kStageNames.size()); ++s) std::fprintf(f.get(), ",%.4f", stage_value(r.times, s));
    const RegistrationResult& g = r.registration;
    std::fprintf(f.get(), ",%d,%zu,%.9g,%d,%.9g,%.9g,%d,%s\n", g.iterations, g.inliers, g.error, g.converged ? 1 : 0,
                 g.min_eigenvalue_rotation, g.min_eigenvalue_translation, r.keyframe ? 1 : 0,
                 g.stop.empty() ? "-" : g.stop.c_str());
  }
}

nlohmann::json make_summary(const RunDescription& d, const SequenceRun& run,
                            const std::optional<AccuracyReport>& accuracy) {
  nlohmann::json j;
  j["canyon"] = {{"version", version()}, {"git_revision", git_revision()}};
  j["sequence"] = d.sequence;
  j["backend"] = d.backend;
  j["threads"] = d.threads;
  j["parameters"] = to_json(d.params);
  j["frames"] = run.frames.size();
  j["dropped_points"] = run.dropped_points;
  j["wall_seconds"] = run.wall_seconds;
  j["frames_per_second"] = run.wall_seconds > 0 ? run.frames.size() / run.wall_seconds : 0.0;
  j["time_ms"] = timing_summary(run.frames);
  std::size_t unconverged = 0;
  for (const auto& f : run.frames) unconverged += (f.index > 0 && !f.registration.converged) ? 1 : 0;
  j["unconverged_frames"] = unconverged;
  if (accuracy) j["accuracy"] = to_json(*accuracy);
  return j;
}

void write_run_outputs(const std::filesystem::path& dir, const RunDescription& d, const SequenceRun& run,
                       const std::optional<AccuracyReport>& accuracy) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output directory " + dir.string() + ": " + ec.message());
  write_trajectory(dir / "poses_kitti.txt", run.trajectory, TrajectoryFormat::kKitti);
  write_trajectory(dir / "poses_tum.txt", run.trajectory, TrajectoryFormat::kTum);
  write_frames_csv(dir / "frames.csv", run.frames);
  std::ofstream(dir / "summary.json") << make_summary(d, run, accuracy).dump(2) << "\n";
}

}  // namespace canyon
