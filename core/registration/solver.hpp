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
  // Solution remapping (Zhang, Kaess and Singh, ICRA 2016): a direction of H whose eigenvalue is below this share
  // of the largest gets no update, so the guess (the prediction) holds along a corridor instead of sliding on
  // noise. H is scaled first so that its rotation and translation blocks have equal traces (radians times the
  // scene's lever arm), which makes the share free of units and scene size. The directions are judged on H at
  // the plain solution (see align_gauss_newton); 0: off (plain Gauss-Newton).
  // Measured at the solution: 0.04-0.33 for the smallest direction on real HDL-32E and HDL-64E pairs and on the
  // simulator's open, canyon and viaduct drives; 0.0013-0.0025 along a corridor (the next direction: 0.010-0.022).
  // Below every non-degenerate scene by 8x, the solve is plain Gauss-Newton there, bit for bit.
  double degeneracy_ratio = 0.005;
};

// The Gauss-Newton step -H^-1 b, restricted to H's well-constrained directions when `degeneracy_ratio` > 0 and
// some direction falls below it; `weak` is set to the number of directions left out.
Vector6d remapped_step(const Matrix6d& H, const Vector6d& b, double degeneracy_ratio, int& weak);

// How a method finds its pose: Gauss-Newton (or LM) on SE(3) over squared residuals, or Newton's method with
// the More-Thuente line search on NDT's score (core/registration/ndt_solver.hpp).
enum class SolverKind { kGaussNewton, kNdtNewton };

// PCL 1.13's NDT settings, with canyon's convergence test by default (see ndt_solver.hpp).
struct NdtSolverParams {
  double outlier_ratio = 0.55;
  double step_size = 0.1;                // the longest step of one iteration, in the chart's units (m, rad)
  double transformation_epsilon = 0.001;  // converged once a step is shorter than this
  int max_iterations = 35;
  bool pcl_convergence = false;  // PCL 1.13's test instead: squared translation of a step <= epsilon
};

struct RegistrationParams {
  SolverKind solver = SolverKind::kGaussNewton;
  CorrespondenceParams correspondence;
  SolverParams gauss_newton;
  NdtSolverParams ndt;
};

// Registers `source` to `target` from the guess T_target_source.
RegistrationResult align(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                         const Eigen::Isometry3d& initial_guess, const RegistrationParams& params);

// Gauss-Newton or LM on SE(3), T <- T exp(dx). With SolverParams::degeneracy_ratio > 0 and a direction weak at
// the solution, solved again from the guess less the solution's weak components, each step remapped.
RegistrationResult align_gauss_newton(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                                      const Eigen::Isometry3d& initial_guess, const CorrespondenceParams& correspondence,
                                      const SolverParams& solver);

}  // namespace canyon
