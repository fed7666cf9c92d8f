#include "core/registration/feature_solver.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/types/error.hpp"

namespace canyon {
namespace {

// The free block of the 6x6 system, at most 6x6: on the stack, as the solve runs every iteration.
using FreeMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using FreeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

constexpr double kDegPerRad = 180.0 / M_PI;

std::size_t count_factors(const std::vector<FeatureFactor>& factors) {
  std::size_t n = 0;
  for (const auto& f : factors) n += f.kind != FeatureFactorKind::kNone;
  return n;
}

// loam_velodyne's degeneracy handling: the projection onto the eigenvectors of H whose eigenvalues reach
// the threshold (its matP = V^-1 V2 with the weak rows of V zeroed).
FreeMatrix strong_directions(const FreeMatrix& H, double threshold) {
  const Eigen::SelfAdjointEigenSolver<FreeMatrix> eig(H);
  FreeMatrix P = FreeMatrix::Zero(H.rows(), H.cols());
  for (int k = 0; k < int(H.rows()); ++k) {
    if (eig.eigenvalues()(k) >= threshold) P += eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose();
  }
  return P;
}

std::vector<int> free_indices(const std::array<bool, 6>& free) {
  std::vector<int> out;
  for (int k = 0; k < 6; ++k) {
    if (free[std::size_t(k)]) out.push_back(k);
  }
  return out;
}

}  // namespace

SweepPose sweep_pose(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.rotation());
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  return SweepPose{to_rigidf(T), Vec3f{float(w.x()), float(w.y()), float(w.z())}};
}

RegistrationResult align_features(Backend& backend, const std::vector<const FeatureMatcher*>& matchers,
                                  const Eigen::Isometry3d& guess, const FeatureSolverParams& params) {
  RegistrationResult result;
  result.T_target_source = guess;
  Eigen::Isometry3d T = guess;
  std::vector<std::vector<FeatureFactor>> factors(matchers.size());
  const std::vector<int> dof = free_indices(params.free);
  const int m = int(dof.size());
  FreeMatrix projection = FreeMatrix::Identity(m, m);
  LinearSystem6 system;
  clear(system);
  const int reassociate = params.reassociate_every > 0 ? params.reassociate_every : 1;
  result.stop = "iteration cap";
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    const SweepPose pose = sweep_pose(T);
    if (iteration % reassociate == 0) {
      backend.match_features(matchers, pose, factors);
      std::size_t found = 0;
      for (const auto& f : factors) found += count_factors(f);
      if (found < params.min_correspondences) {
        result.stop = std::to_string(found) + " correspondences (fewer than " +
                      std::to_string(params.min_correspondences) + ")";
        break;
      }
    }
    FeatureCost cost = params.cost;
    if (iteration < params.weights_from_iteration) cost.weighting = FeatureWeighting::kNone;
    system = backend.linearize_features(factors, pose, cost);
    if (!is_finite(system)) throw InputError("feature registration produced a non-finite system");
    if (system.inliers < 6) {
      result.stop = "fewer than 6 weighted correspondences";
      break;
    }
    // The free block of the system: H_ff dx_f = -b_f.
    const Matrix6d H6 = to_matrix(system);
    const Vector6d b6 = to_vector(system);
    FreeMatrix H(m, m);
    FreeVector b(m);
    for (int i = 0; i < m; ++i) {
      b(i) = b6(dof[std::size_t(i)]);
      for (int j = 0; j < m; ++j) H(i, j) = H6(dof[std::size_t(i)], dof[std::size_t(j)]);
    }
    if (iteration == 0 && params.degeneracy_threshold > 0) projection = strong_directions(H, params.degeneracy_threshold);
    const FreeVector step = params.step_scale * (projection * H.ldlt().solve(-b));
    Vector6d dx = Vector6d::Zero();
    for (int i = 0; i < m; ++i) dx(dof[std::size_t(i)]) = step(i);
    if (!dx.allFinite()) {
      result.stop = "singular system";
      break;
    }
    T = orthonormalized(T * se3_exp(dx));
    result.iterations = iteration + 1;
    result.T_target_source = T;
    if (dx.head<3>().norm() * kDegPerRad < params.rotation_epsilon_deg &&
        dx.tail<3>().norm() < params.translation_epsilon) {
      result.converged = true;
      result.stop = "converged";
      break;
    }
  }
  if (result.stop == "iteration cap" && params.rotation_epsilon_deg <= 0 && params.translation_epsilon <= 0) {
    result.converged = true;  // a fixed schedule (A-LOAM's, F-LOAM's Ceres loops) ran to its end
    result.stop = "schedule done";
  }
  set_system(result, system);
  return result;
}

}  // namespace canyon
