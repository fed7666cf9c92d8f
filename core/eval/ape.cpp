#include "core/eval/ape.hpp"

#include <string>

#include "core/types/error.hpp"

namespace canyon::eval {

MetricResult absolute_pose_error(const Trajectory& reference, const Trajectory& estimate, PoseRelation relation) {
  if (reference.size() != estimate.size()) {
    throw InputError("APE needs associated trajectories of equal length, got a reference of " +
                     std::to_string(reference.size()) + " poses and an estimate of " + std::to_string(estimate.size()));
  }
  if (reference.empty()) throw InputError("APE of empty trajectories is undefined");
  MetricResult r;
  r.errors.reserve(reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    r.pairs.emplace_back(i, i);
    if (relation == PoseRelation::kTranslationPart || relation == PoseRelation::kPointDistance) {
      r.errors.push_back((estimate.poses[i].translation() - reference.poses[i].translation()).norm());
    } else {
      r.errors.push_back(relation_error(estimate.poses[i].inverse() * reference.poses[i], relation));
    }
  }
  r.statistics = compute_statistics(r.errors);
  return r;
}

}  // namespace canyon::eval
