#include "core/registration/ndt_solver.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "core/registration/euler_chart.hpp"
#include "core/registration/more_thuente.hpp"

namespace canyon {
RegistrationResult align_ndt(Backend& backend, const BackendTarget& target, const BackendCloud& source,
                             const Eigen::Isometry3d& initial_guess, CorrespondenceParams correspondence,
                             const NdtSolverParams& params) {
  auto evaluate = [&](const Vector6d& p, bool hessian) {
    correspondence.ndt_derivatives = euler_derivatives(p);
    correspondence.ndt_hessian = hessian;
    return backend.linearize(target, source, to_rigidf(euler_pose(p)), correspondence);
  };
  RegistrationResult result;
  Vector6d p = euler_coordinates(initial_guess);
  LinearSystem6 system = evaluate(p, true);

  result.stop = "iteration cap";
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    if (system.inliers == 0) {  // nothing scores: keep the last pose
      result.stop = "no target voxel scores the scan";
      break;
    }
    if (!is_finite(system)) {
      result.stop = "non-finite score";
      break;
    }
    const Matrix6d H = to_matrix(system);
    const Vector6d b = to_vector(system);
    Vector6d direction = Eigen::JacobiSVD<Matrix6d>(H, Eigen::ComputeFullU | Eigen::ComputeFullV).solve(-b);
    const double newton_length = direction.norm();
    if (!(newton_length > 0.0) || !std::isfinite(newton_length)) {
      result.converged = newton_length == 0.0;
      result.stop = result.converged ? "converged" : "singular Hessian";
      break;
    }
    direction /= newton_length;
    // phi(a) = cost at p + a direction, phi'(a) = b . direction; the line search wants a descent direction.
    double dphi0 = b.dot(direction);
    if (dphi0 >= 0.0) {
      direction = -direction;
      dphi0 = -dphi0;
    }
    result.iterations = iteration + 1;
    // As PCL: the first trial with the Hessian, later trials without, and the Hessian recomputed at the
    // step finally taken if there were later trials.
    LinearSystem6 at_step = system;
    int evaluations = 0;
    const auto along = [&](double a) {
      at_step = evaluate(p + a * direction, evaluations++ == 0);
      return LineSearchPoint{at_step.error, to_vector(at_step).dot(direction)};
    };
    LineSearchParams search;
    search.step_init = newton_length;
    search.step_max = params.step_size;
    search.step_min = params.transformation_epsilon / 2.0;
    const double step = dphi0 == 0.0 ? 0.0 : more_thuente_step({system.error, dphi0}, search, along);
    const Vector6d delta = step * direction;
    p += delta;
    if (evaluations > 1) at_step = evaluate(p, true);
    system = step == 0.0 ? system : at_step;
    // A short step means convergence only when Newton's own step was short too: a line search that stops
    // at step_min along a poor direction (an indefinite Hessian far from the optimum) is no evidence.
    const bool small = params.pcl_convergence
                           ? delta.tail<3>().squaredNorm() <= params.transformation_epsilon
                           : delta.norm() < params.transformation_epsilon && newton_length < params.step_size;
    if (small) {
      result.converged = true;
      result.stop = "converged";
      break;
    }
  }

  result.T_target_source = euler_pose(p);
  set_system(result, system);
  return result;
}

}  // namespace canyon
