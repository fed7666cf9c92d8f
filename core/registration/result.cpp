#include "core/registration/result.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace canyon {

Matrix6d to_matrix(const LinearSystem6& s) {
  Matrix6d H;
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) H(r, c) = H(c, r) = s.H[sym6_index(r, c)];
  }
  return H;
}

Vector6d to_vector(const LinearSystem6& s) { return Eigen::Map<const Vector6d>(s.b); }

bool is_finite(const LinearSystem6& s) {
  for (double h : s.H) {
    if (!std::isfinite(h)) return false;
  }
  for (double b : s.b) {
    if (!std::isfinite(b)) return false;
  }
  return std::isfinite(s.error);
}

void set_system(RegistrationResult& result, const LinearSystem6& system) {
  result.H = to_matrix(system);
  result.b = to_vector(system);
  result.error = system.error;
  result.inliers = system.inliers;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> rot(result.H.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> trans(result.H.bottomRightCorner<3, 3>(),
                                                             Eigen::EigenvaluesOnly);
  result.min_eigenvalue_rotation = rot.eigenvalues()(0);
  result.min_eigenvalue_translation = trans.eigenvalues()(0);
}

}  // namespace canyon
