#include "core/eval/camera_to_lidar.hpp"

namespace canyon::eval {

Trajectory camera_to_lidar(const Trajectory& camera_poses, const Eigen::Isometry3d& velo_to_cam) {
  Trajectory out = camera_poses;
  const Eigen::Isometry3d cam_to_velo = velo_to_cam.inverse();
  for (Eigen::Isometry3d& pose : out.poses) pose = cam_to_velo * pose * velo_to_cam;
  return out;
}

}  // namespace canyon::eval
