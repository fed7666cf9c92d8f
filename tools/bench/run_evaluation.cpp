#include "tools/bench/run_evaluation.hpp"

#include <cmath>
#include <optional>

#include "core/eval/alignment.hpp"
#include "core/eval/kitti_metric.hpp"
#include "core/eval/motion_difference.hpp"
#include "core/eval/rpe.hpp"
#include "core/odometry/accuracy.hpp"
#include "core/odometry/run_outputs.hpp"
#include "core/types/error.hpp"
#include "tools/bench/box_stats.hpp"
#include "tools/bench/consistency.hpp"
#include "tools/bench/frame_factors.hpp"

namespace canyon::bench {
namespace {

using nlohmann::json;

std::optional<Trajectory> ground_truth_of(const Sequence& sequence, std::size_t frames) {
  if (!sequence.ground_truth || sequence.ground_truth->size() < frames) return std::nullopt;
  Trajectory gt;
  for (std::size_t i = 0; i < frames; ++i)
    gt.push_back(sequence.ground_truth->stamps[i], sequence.ground_truth->poses[i]);
  return gt;
}

std::vector<double> path_distances(const Trajectory& t) {
  std::vector<double> d(t.size(), 0.0);
  for (std::size_t i = 1; i < t.size(); ++i)
    d[i] = d[i - 1] + (t.poses[i].translation() - t.poses[i - 1].translation()).norm();
  return d;
}

void add_positions(json& out, const Trajectory& t) {
  std::vector<double> x, y, z;
  for (const auto& p : t.poses) {
    x.push_back(p.translation().x());
    y.push_back(p.translation().y());
    z.push_back(p.translation().z());
  }
  out["x"] = x;
  out["y"] = y;
  out["z"] = z;
}

eval::MetricResult rpe(const Trajectory& gt, const Trajectory& est, eval::PoseRelation relation, double delta,
                       eval::DeltaUnit unit) {
  eval::RpeOptions o;
  o.relation = relation;
  o.pairs.delta = delta;
  o.pairs.unit = unit;
  return eval::relative_pose_error(gt, est, o);
}

json rpe_over_meters(const Trajectory& gt, const Trajectory& est, double delta) {
  json j = {{"delta_m", delta}};
  try {
    const auto t = rpe(gt, est, eval::PoseRelation::kTranslationPart, delta, eval::DeltaUnit::kMeters);
    const auto r = rpe(gt, est, eval::PoseRelation::kAngleDeg, delta, eval::DeltaUnit::kMeters);
    j["translation_m"] = canyon::to_json(t.statistics);
    j["rotation_deg"] = canyon::to_json(r.statistics);
  } catch (const InputError& e) {
    j["skipped"] = e.what();
  }
  return j;
}

json kitti_drift(const Trajectory& gt, const Trajectory& est) {
  try {
    const eval::KittiResult k = eval::kitti_odometry_error(gt, est);
    return {{"translation_percent", double(k.translation_error) * 100.0},
            {"rotation_deg_per_100m", double(k.rotation_error) * (180.0 / M_PI) * 100.0},
            {"segments", k.segments.size()}};
  } catch (const InputError& e) {
    return {{"skipped", e.what()}};
  }
}

// Accuracy, per-frame errors and the aligned trajectory; returns the per-frame translation errors.
std::vector<double> against_ground_truth(json& run, const Trajectory& gt, const Trajectory& est,
                                         const EvaluationSettings& settings) {
  const AccuracyReport report = evaluate_accuracy(gt, est);
  json accuracy = canyon::to_json(report);
  if (settings.delta_meters > 0) accuracy["rpe_delta_meters"] = rpe_over_meters(gt, est, settings.delta_meters);
  accuracy["kitti"] = kitti_drift(gt, est);
  run["accuracy"] = accuracy;
  const auto t = rpe(gt, est, eval::PoseRelation::kTranslationPart, 1, eval::DeltaUnit::kFrames).errors;
  run["per_frame"]["rpe_translation_m"] = t;
  run["per_frame"]["rpe_rotation_deg"] =
      rpe(gt, est, eval::PoseRelation::kAngleDeg, 1, eval::DeltaUnit::kFrames).errors;
  const auto mode = report.ape_alignment == "origin" ? eval::AlignmentMode::kOrigin : eval::AlignmentMode::kSe3;
  add_positions(run["per_frame"], eval::align_trajectory(est, gt, mode).aligned);
  run["per_frame"]["distance_m"] = path_distances(gt);
  return t;
}

// The consistency score, the raw trajectory and the estimate's own motion difference; returns the
// per-pair consistency.
std::vector<double> without_ground_truth(json& run, const Sequence& sequence, const Trajectory& est,
                                         const json& parameters) {
  const ConsistencyScore score = consistency_score(sequence, est, parameters["downsample"]["min_range"].get<float>(),
                                                   parameters["downsample"]["max_range"].get<float>());
  run["consistency"] = {{"mean_m", score.mean}, {"leaf_m", kConsistencyLeaf}};
  run["per_frame"]["consistency_m"] = score.per_pair;
  run["per_frame"]["motion_difference"] = eval::motion_difference(est).factors;
  add_positions(run["per_frame"], est);
  run["per_frame"]["distance_m"] = path_distances(est);
  return score.per_pair;
}

}  // namespace

json describe_sequence(const std::string& label, const Sequence& sequence, std::size_t frames) {
  json j = {{"label", label},   {"path", sequence.root.string()}, {"scans", sequence.size()},
            {"frames", frames}, {"ground_truth", false},          {"factors_source", nullptr}};
  const auto gt = ground_truth_of(sequence, frames);
  if (!gt) return j;
  j["ground_truth"] = true;
  add_positions(j["per_frame"], *gt);
  const std::vector<double> distance = path_distances(*gt);
  j["per_frame"]["distance_m"] = distance;
  j["path_length_m"] = distance.empty() ? 0.0 : distance.back();
  if (frames >= 2) {
    const FrameFactors f = frame_factors(sequence, *gt, frames);
    j["factors"] = {{"motion_difference", f.motion_difference},
                    {"moving_share", f.moving_share},
                    {"mask_elevation_deg", f.mask_elevation_deg}};
    if (!f.source.empty()) j["factors_source"] = f.source;
  }
  return j;
}

json evaluate_run(const RunFiles& files, const std::filesystem::path& report_dir, const Sequence& sequence,
                  const EvaluationSettings& settings) {
  const json& s = files.summary;
  json run = {{"dir", std::filesystem::relative(files.dir, report_dir).generic_string()},
              {"method", run_method(files)},
              {"backend", run_backend(files)}};
  if (files.failed) {
    run["status"] = "failed";
    run["error"] = s.value("error", std::string("unknown"));
    return run;
  }
  run["status"] = "ok";
  for (const char* key : {"threads", "frames", "unconverged_frames", "wall_seconds", "frames_per_second", "parameters"})
    run[key] = s.value(key, json());
  run["canyon"] = s.value("canyon", json());
  run["time_ms"] = timing_summary(files.frames);
  std::vector<double> total_ms;
  for (const auto& f : files.frames) total_ms.push_back(f.times.total);
  run["per_frame"]["total_ms"] = total_ms;
  if (!total_ms.empty()) run["boxplots"]["time_total_ms"] = to_json(box_stats(total_ms));

  const Trajectory& est = files.trajectory;
  if (est.size() < 2) {
    run["note"] = "fewer than two frames: no accuracy or consistency";
    return run;
  }
  const auto gt = ground_truth_of(sequence, est.size());
  const std::vector<double> errors =
      gt ? against_ground_truth(run, *gt, est, settings) : without_ground_truth(run, sequence, est, s["parameters"]);
  run["boxplots"][gt ? "rpe_translation_m" : "consistency_m"] = to_json(box_stats(errors));
  return run;
}

}  // namespace canyon::bench
