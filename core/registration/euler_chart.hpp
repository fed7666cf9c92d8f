#pragma once
// PCL's pose chart for NDT: p = (roll, pitch, yaw, tx, ty, tz) with T(p) = Trans(t) Rx(roll) Ry(pitch) Rz(yaw),
// here in the tangent order (rotation, translation) of canyon's linear systems.
#include "core/math/ndt_factor.hpp"
#include "core/math/se3.hpp"

namespace canyon {

// The chart's coordinates of T (pitch in [-pi/2, pi/2]).
Vector6d euler_coordinates(const Eigen::Isometry3d& T);
Eigen::Isometry3d euler_pose(const Vector6d& p);
// dR/dk and d2R/dk dl of R(roll, pitch, yaw) at p, for the per-point NDT derivatives.
EulerDerivatives euler_derivatives(const Vector6d& p);

}  // namespace canyon
