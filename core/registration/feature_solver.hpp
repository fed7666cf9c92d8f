#pragma once
// Gauss-Newton over the LOAM family's point-to-line and point-to-plane factors (shared/docs/loam-family.md
// C.2 and C.4), on SE(3) with the update T <- T exp(dx) of the point-wise solver. Every variant is a
// schedule of the same loop: re-associate every `reassociate_every` iterations (loam_velodyne's
// odometry: 5, its mapping: 1, A-LOAM's and F-LOAM's Ceres loops: 4 = one outer loop), weight the
// residuals, project out weak directions, damp the step, stop on a small step or the cap.
#include <array>
#include <string>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/registration/result.hpp"

namespace canyon {

struct FeatureSolverParams {
  int max_iterations = 8;
  int reassociate_every = 4;
  FeatureCost cost;
  int weights_from_iteration = 0;  // loam_velodyne's odometry weights only from its 5th iteration on
  double step_scale = 1.0;         // loam_velodyne's odometry takes 0.05 of each Gauss-Newton step
  // loam_velodyne: at the first iteration, directions whose eigenvalue of H is below this are frozen for
  // the whole solve (10 in odometry, 100 in mapping); 0 disables.
  double degeneracy_threshold = 0.0;
  double rotation_epsilon_deg = 0.0;  // converged when a step turns less than this...
  double translation_epsilon = 0.0;   // ...and moves less than this (m); 0 and 0: run the whole schedule
  std::size_t min_correspondences = 10;
  // The tangent directions solved for, (rotation x, y, z, translation x, y, z); the others stay at the
  // guess. LeGO-LOAM's two steps: ground planes fix roll, pitch and z; edges then yaw, x and y.
  std::array<bool, 6> free = {true, true, true, true, true, true};
};

// Registers the features of `matchers` from the guess (a pose at the sweep's end; interpolated per point by
// each factor's s). stop says why the loop ended; with too few correspondences the guess is returned.
RegistrationResult align_features(Backend& backend, const std::vector<const FeatureMatcher*>& matchers,
                                  const Eigen::Isometry3d& guess, const FeatureSolverParams& params);

SweepPose sweep_pose(const Eigen::Isometry3d& T);

}  // namespace canyon
