#pragma once
#include <Eigen/Geometry>
#include <string>

#include "core/math/linear_system.hpp"
#include "core/math/se3.hpp"

namespace canyon {

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  Matrix6d H = Matrix6d::Zero();  // at the final pose, tangent order (rotation, translation)
  Vector6d b = Vector6d::Zero();
  double error = 0.0;
  int iterations = 0;
  std::size_t inliers = 0;
  bool converged = false;
  // Why the solver stopped: "converged", "iteration cap", or the reason it could not go on (too few
  // correspondences, no target voxel scoring the scan, a singular system). Empty when nothing was solved.
  std::string stop;
  // Degeneracy signals: the smallest eigenvalues of the rotation and translation blocks of H. A value near
  // zero means some rotation or translation is not constrained by the scene (a corridor, a single plane).
  double min_eigenvalue_rotation = 0.0;
  double min_eigenvalue_translation = 0.0;
  // Directions of H the solver left at the guess (solution remapping, SolverParams::degeneracy_ratio): the most
  // in any iteration.
  int remapped_directions = 0;
};

Matrix6d to_matrix(const LinearSystem6& system);
Vector6d to_vector(const LinearSystem6& system);
// Every entry of H, b and the error is finite.
bool is_finite(const LinearSystem6& system);
// Fills H, b, error, inliers and the degeneracy signals of `result` from `system`.
void set_system(RegistrationResult& result, const LinearSystem6& system);

}  // namespace canyon
