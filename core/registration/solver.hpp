#pragma once
// Gauss-Newton and Levenberg-Marquardt on SE(3). The backend linearises at a pose; the solver owns the
// update T <- T exp(dx), the damping and the convergence test, so every backend and method stops the same way.
#include "core/backend/backend.hpp"
#include "core/registration/result.hpp"

namespace canyon {

struct SolverParams {
  int max_iterations = 20;
  // Gauss-Newton by default: LM's test "accept only if the error drops" misfires when a step brings new
  // correspondences within range (more inliers, more error), which stalls it from starts 10 degrees off.
  bool levenberg_marquardt = false;
  double initial_lambda = 1e-4;     // LM damping, relative to nothing: added to the diagonal of H
  int max_inner_iterations = 10;    // LM retries with more damping before giving up on an iteration
  double rotation_epsilon = 5e-4;     // rad: converged when the update's rotation is smaller...
  double translation_epsilon = 5e-4;  // m: ...and its translation too
};

// Registers `source` to `target` from the guess T_target_source.
RegistrationResult align(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                         const Eigen::Isometry3d& initial_guess, const CorrespondenceParams& correspondence,
                         const SolverParams& solver);

}  // namespace canyon
