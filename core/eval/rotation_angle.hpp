#pragma once
// The rotation angle of a 3x3 matrix as evo measures it (lie_algebra.so3_log_angle, i.e. the norm of
// scipy's Rotation.from_matrix(R).as_rotvec()). Trajectory files store rotations to 7-9 digits, so they
// are not exactly orthonormal, and formulas that agree on true rotations disagree on them: acos of the
// trace turns their ~1e-7 rounding into ~5e-4 rad (KITTI_00's per-frame RPE angles read 100 % off), while
// this quaternion route rests on the antisymmetric part and matches evo to 1e-14.
#include <Eigen/Core>

namespace canyon::eval {

// In radians, in [0, pi].
double rotation_angle_of(const Eigen::Matrix3d& R);

}  // namespace canyon::eval
