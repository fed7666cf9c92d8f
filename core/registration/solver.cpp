#include "core/registration/solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/registration/ndt_solver.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

bool small_update(const Vector6d& dx, const SolverParams& p) {
  return dx.head<3>().norm() < p.rotation_epsilon && dx.tail<3>().norm() < p.translation_epsilon;
}

// H scaled so that its rotation and translation blocks have equal traces, x = S y with S = diag(1/L, 1/L, 1/L,
// 1, 1, 1): y's rotation is in metres of arc at the lever arm L. Its eigenvalues ascend; the first `weak` are below
// the ratio of the largest.
struct ScaledEigen {
  Vector6d s = Vector6d::Ones();
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig;
  int weak = 0;
};

bool scaled_eigen(const Matrix6d& H, double degeneracy_ratio, ScaledEigen& out) {
  const double rotation_trace = H.topLeftCorner<3, 3>().trace(), translation_trace = H.bottomRightCorner<3, 3>().trace();
  if (!(degeneracy_ratio > 0.0 && rotation_trace > 0.0 && translation_trace > 0.0)) return false;
  out.s.head<3>().setConstant(1.0 / std::sqrt(rotation_trace / translation_trace));
  out.eig.compute(out.s.asDiagonal() * H * out.s.asDiagonal());
  const double floor = degeneracy_ratio * out.eig.eigenvalues()(5);
  out.weak = 0;
  for (int k = 0; k < 6; ++k) out.weak += out.eig.eigenvalues()(k) < floor;
  return out.weak > 0;
}

// Gauss-Newton or LM from `T`, every step remapped when solver.degeneracy_ratio > 0.
RegistrationResult solve(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                         Eigen::Isometry3d T, const CorrespondenceParams& correspondence, const SolverParams& solver) {
  RegistrationResult result;
  LinearSystem6 system = backend.linearize(target, source, to_rigidf(T), correspondence);
  double lambda = solver.initial_lambda;

  result.stop = "iteration cap";
  for (int iteration = 0; iteration < solver.max_iterations; ++iteration) {
    if (!is_finite(system)) throw InputError("registration produced a non-finite system (NaN in the input?)");
    if (system.inliers < 6) {  // fewer correspondences than unknowns: keep the last pose
      result.stop = "fewer than 6 correspondences";
      break;
    }
    const Matrix6d H = to_matrix(system);
    const Vector6d b = to_vector(system);
    result.iterations = iteration + 1;

    if (!solver.levenberg_marquardt) {
      int weak = 0;
      const Vector6d dx = remapped_step(H, b, solver.degeneracy_ratio, weak);
      result.remapped_directions = std::max(result.remapped_directions, weak);
      if (!dx.allFinite()) {
        result.stop = "singular system";
        break;
      }
      T = orthonormalized(T * se3_exp(dx));
      if (small_update(dx, solver)) {
        // The step is below the thresholds: H and b from one step earlier describe this pose as well, so
        // the final pose costs no further linearisation.
        result.converged = true;
        result.stop = "converged";
        break;
      }
      system = backend.linearize(target, source, to_rigidf(T), correspondence);
      continue;
    }

    // Levenberg-Marquardt: accept an update only if it does not raise the error; otherwise damp harder.
    // A proposed update below the thresholds means we are at the minimum (to float resolution): stop.
    bool accepted = false;
    bool converged = false;  // the first proposal is below the thresholds
    for (int inner = 0; inner < solver.max_inner_iterations; ++inner) {
      int weak = 0;
      const Vector6d dx = remapped_step(H + lambda * Matrix6d::Identity(), b, solver.degeneracy_ratio, weak);
      result.remapped_directions = std::max(result.remapped_directions, weak);
      if (!dx.allFinite()) break;
      converged = inner == 0 && small_update(dx, solver);
      const Eigen::Isometry3d candidate = orthonormalized(T * se3_exp(dx));
      const LinearSystem6 next = backend.linearize(target, source, to_rigidf(candidate), correspondence);
      if (next.inliers >= 6 && next.error <= system.error) {
        T = candidate;
        system = next;
        lambda = std::max(lambda * 0.1, 1e-10);
        accepted = true;
        break;
      }
      if (converged) break;
      lambda *= 10.0;
    }
    if (converged || !accepted) {
      // Either the update fell below the thresholds, or no step, however damped, lowers the error: a
      // minimum to the resolution of the float residuals.
      result.converged = true;
      result.stop = "converged";
      break;
    }
  }

  result.T_target_source = T;
  set_system(result, system);
  return result;
}

}  // namespace

Vector6d remapped_step(const Matrix6d& H, const Vector6d& b, double degeneracy_ratio, int& weak) {
  ScaledEigen e;
  weak = 0;
  if (!scaled_eigen(H, degeneracy_ratio, e)) return H.ldlt().solve(-b);
  weak = e.weak;
  const Vector6d gradient = -(e.s.asDiagonal() * b);
  Vector6d y = Vector6d::Zero();
  for (int k = weak; k < 6; ++k) {
    y += e.eig.eigenvectors().col(k) * (e.eig.eigenvectors().col(k).dot(gradient) / e.eig.eigenvalues()(k));
  }
  return e.s.asDiagonal() * y;
}

RegistrationResult align(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                         const Eigen::Isometry3d& initial_guess, const RegistrationParams& params) {
  if (params.solver == SolverKind::kNdtNewton) {
    return align_ndt(backend, target, source, initial_guess, params.correspondence, params.ndt);
  }
  return align_gauss_newton(backend, target, source, initial_guess, params.correspondence, params.gauss_newton);
}

RegistrationResult align_gauss_newton(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                                      const Eigen::Isometry3d& initial_guess, const CorrespondenceParams& correspondence,
                                      const SolverParams& solver) {
  // Which directions the scene leaves free is judged at the solution: far from it (a prediction a metre off) the
  // correspondences are few and wrong, and a street can look like a corridor. A scene weak at the solution is
  // solved again from the guess with the free solution's weak components taken out, every step remapped.
  SolverParams plain = solver;
  plain.degeneracy_ratio = 0.0;
  const RegistrationResult free = solve(backend, target, source, initial_guess, correspondence, plain);
  ScaledEigen e;
  if (!free.T_target_source.matrix().allFinite() || !scaled_eigen(free.H, solver.degeneracy_ratio, e)) return free;
  Vector6d y = e.s.cwiseInverse().asDiagonal() * se3_log(initial_guess.inverse() * free.T_target_source);
  for (int k = 0; k < e.weak; ++k) y -= e.eig.eigenvectors().col(k) * e.eig.eigenvectors().col(k).dot(y);
  const Eigen::Isometry3d held = orthonormalized(initial_guess * se3_exp(e.s.asDiagonal() * y));
  RegistrationResult out = solve(backend, target, source, held, correspondence, solver);
  out.iterations += free.iterations;
  out.remapped_directions = std::max(out.remapped_directions, e.weak);
  return out;
}

}  // namespace canyon
