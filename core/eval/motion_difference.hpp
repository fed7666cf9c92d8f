#pragma once
// The benchmark paper's motion-difference factor (Eq. 33): for consecutive frames k, k+1 the relative
// motion T = T_k^-1 T_{k+1}, its twist xi = log(T)^v = (phi, rho) with phi = log_SO3(R) and
// rho = V(phi)^-1 t (V the left Jacobian of SO(3)), and the factor |xi| = sqrt(|rho|^2 + |phi|^2) in
// mixed m / rad. rho, not t, is the recorded choice; the two differ slightly on curved motion.
// Compute it on the reference trajectory, or on the estimate when there is none.
#include <vector>

#include "core/eval/pose_pairs.hpp"
#include "core/eval/statistics.hpp"
#include "core/math/se3.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::eval {

struct MotionDifference {
  std::vector<double> factors;  // one per pair (k, k+1)
  std::vector<Vector6d, Eigen::aligned_allocator<Vector6d>> twists;  // (phi, rho)
  IndexPairs pairs;
  Statistics statistics;
};

double motion_difference_factor(const Eigen::Isometry3d& relative_motion);

// Throws InputError for fewer than 2 poses.
MotionDifference motion_difference(const Trajectory& trajectory);

}  // namespace canyon::eval
