#include "core/odometry/accuracy.hpp"

#include "core/eval/alignment.hpp"
#include "core/eval/ape.hpp"
#include "core/eval/rpe.hpp"
#include "core/types/error.hpp"

namespace canyon {

AccuracyReport evaluate_accuracy(const Trajectory& ground_truth, const Trajectory& estimate) {
  if (ground_truth.size() != estimate.size()) {
    throw InputError("ground truth has " + std::to_string(ground_truth.size()) + " poses, the estimate " +
                     std::to_string(estimate.size()));
  }
  AccuracyReport r;
  eval::RpeOptions rpe;
  rpe.relation = eval::PoseRelation::kTranslationPart;
  r.rpe_translation = eval::relative_pose_error(ground_truth, estimate, rpe).statistics;
  rpe.relation = eval::PoseRelation::kAngleDeg;
  r.rpe_rotation_deg = eval::relative_pose_error(ground_truth, estimate, rpe).statistics;
  eval::Alignment aligned;
  try {
    aligned = eval::align_trajectory(estimate, ground_truth, eval::AlignmentMode::kSe3);
  } catch (const InputError&) {
    aligned = eval::align_trajectory(estimate, ground_truth, eval::AlignmentMode::kOrigin);
    r.ape_alignment = "origin";
  }
  r.ape_translation = eval::absolute_pose_error(ground_truth, aligned.aligned).statistics;
  return r;
}

nlohmann::json to_json(const eval::Statistics& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"sse", s.sse},       {"count", s.count}};
}

nlohmann::json to_json(const AccuracyReport& r) {
  return {{"rpe_translation_m", to_json(r.rpe_translation)},
          {"rpe_rotation_deg", to_json(r.rpe_rotation_deg)},
          {"ape_translation_m", to_json(r.ape_translation)},
          {"ape_alignment", r.ape_alignment}};
}

}  // namespace canyon
