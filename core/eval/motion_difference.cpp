#include "core/eval/motion_difference.hpp"

#include <string>

#include "core/types/error.hpp"

namespace canyon::eval {

double motion_difference_factor(const Eigen::Isometry3d& relative_motion) { return se3_log(relative_motion).norm(); }

MotionDifference motion_difference(const Trajectory& trajectory) {
  if (trajectory.size() < 2) {
    throw InputError("the motion difference needs at least 2 poses, got " + std::to_string(trajectory.size()));
  }
  MotionDifference m;
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) {
    const Vector6d xi = se3_log(trajectory.poses[k].inverse() * trajectory.poses[k + 1]);
    m.twists.push_back(xi);
    m.factors.push_back(xi.norm());
    m.pairs.emplace_back(k, k + 1);
  }
  m.statistics = compute_statistics(m.factors);
  return m;
}

}  // namespace canyon::eval
