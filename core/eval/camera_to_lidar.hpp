#pragma once
// KITTI's ground truth gives camera-0 poses. With the calibration Tr (velodyne -> camera 0), the LiDAR
// trajectory is T_velo_i = Tr^-1 P_i Tr, what a LiDAR odometry estimate should be compared with.
#include <Eigen/Geometry>

#include "core/types/trajectory.hpp"

namespace canyon::eval {

Trajectory camera_to_lidar(const Trajectory& camera_poses, const Eigen::Isometry3d& velo_to_cam);

}  // namespace canyon::eval
