#pragma once
// SE(3) on the host, in double, with Eigen: exponential and logarithm maps, and the conversion to the
// float form the per-point kernels take. Tangent vectors are ordered (rotation, translation).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/math/rigid.hpp"

namespace canyon {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d skew(const Eigen::Vector3d& v);
Eigen::Matrix3d so3_exp(const Eigen::Vector3d& omega);
Eigen::Vector3d so3_log(const Eigen::Matrix3d& R);
// Left Jacobian V of SO(3): t = V(omega) rho in the SE(3) exponential.
Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& omega);
Eigen::Isometry3d se3_exp(const Vector6d& xi);
Vector6d se3_log(const Eigen::Isometry3d& T);

// Rotation angle of T in radians and its translation norm.
double rotation_angle(const Eigen::Isometry3d& T);
double translation_norm(const Eigen::Isometry3d& T);

// Re-orthonormalises a rotation that accumulated rounding (nearest rotation by SVD).
Eigen::Isometry3d orthonormalized(const Eigen::Isometry3d& T);

Rigidf to_rigidf(const Eigen::Isometry3d& T);

}  // namespace canyon
