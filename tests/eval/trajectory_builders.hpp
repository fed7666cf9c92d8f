#pragma once
// Small hand-built trajectories for the eval tests.
#include <Eigen/Geometry>
#include <functional>

#include "core/types/trajectory.hpp"

namespace canyon::eval::test {

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

inline Eigen::Isometry3d rotation_z(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// Poses pose(0) .. pose(n - 1), stamped 0, 1, 2, ...
inline Trajectory trajectory_of(std::size_t n, const std::function<Eigen::Isometry3d(std::size_t)>& pose) {
  Trajectory t;
  for (std::size_t k = 0; k < n; ++k) t.push_back(double(k), pose(k));
  return t;
}

}  // namespace canyon::eval::test
