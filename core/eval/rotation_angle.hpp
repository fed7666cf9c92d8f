#pragma once
// The rotation angle of a 3x3 matrix as evo measures it (lie_algebra.so3_log_angle, i.e. the norm of
// scipy's Rotation.from_matrix(R).as_rotvec()). Trajectory files store rotations to 7-9 digits, so they
// are not exactly orthonormal, and formulas that agree on true rotations disagree on them: acos of the
// trace loses everything below ~1e-4 rad, while this quaternion route depends on the antisymmetric part.
#include <Eigen/Core>

namespace canyon::eval {

// In radians, in [0, pi].
double rotation_angle_of(const Eigen::Matrix3d& R);

}  // namespace canyon::eval
