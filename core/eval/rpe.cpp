#include "core/eval/rpe.hpp"

#include <cmath>
#include <string>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

Eigen::Isometry3d relative(const Trajectory& t, std::size_t i, std::size_t j) {
  return t.poses[i].inverse() * t.poses[j];  // Isometry inverse: the transposed rotation
}

double distance(const Trajectory& t, std::size_t i, std::size_t j) {
  return (t.poses[j].translation() - t.poses[i].translation()).norm();
}

}  // namespace

MetricResult relative_pose_error(const Trajectory& reference, const Trajectory& estimate, const RpeOptions& options) {
  if (reference.size() != estimate.size()) {
    throw InputError("RPE needs associated trajectories of equal length, got a reference of " +
                     std::to_string(reference.size()) + " poses and an estimate of " + std::to_string(estimate.size()));
  }
  if (reference.size() < 2) {
    throw InputError("RPE needs at least 2 poses, got " + std::to_string(reference.size()));
  }
  MetricResult r;
  r.pairs = select_pose_pairs(options.pairs_from_reference ? reference : estimate, options.pairs);
  r.errors.reserve(r.pairs.size());
  for (const auto& [i, j] : r.pairs) {
    if (options.relation == PoseRelation::kPointDistance) {
      r.errors.push_back(std::abs(distance(reference, i, j) - distance(estimate, i, j)));
    } else {
      const Eigen::Isometry3d E = relative(reference, i, j).inverse() * relative(estimate, i, j);
      r.errors.push_back(relation_error(E, options.relation));
    }
  }
  r.statistics = compute_statistics(r.errors);
  return r;
}

}  // namespace canyon::eval
