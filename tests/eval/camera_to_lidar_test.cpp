#include "core/eval/camera_to_lidar.hpp"

#include <gtest/gtest.h>

#include "tests/eval/trajectory_builders.hpp"

namespace canyon::eval {
namespace {

TEST(CameraToLidar, ConjugatesEachPoseByTheCalibration) {
  // KITTI's Tr maps velodyne axes (x forward, y left, z up) to camera axes (z forward, x right, y down).
  Eigen::Isometry3d velo_to_cam = Eigen::Isometry3d::Identity();
  velo_to_cam.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  velo_to_cam.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  Trajectory camera;
  camera.push_back(0.0, Eigen::Isometry3d::Identity());
  camera.push_back(0.1, test::translation(0, 0, 2));  // 2 m straight ahead of the camera
  const Trajectory lidar = camera_to_lidar(camera, velo_to_cam);
  EXPECT_TRUE(lidar.poses[0].isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  EXPECT_TRUE(lidar.poses[1].translation().isApprox(Eigen::Vector3d(2, 0, 0), 1e-12));  // 2 m forward in x
  EXPECT_TRUE(lidar.poses[1].linear().isIdentity(1e-12));
  EXPECT_EQ(lidar.stamps, camera.stamps);
}

}  // namespace
}  // namespace canyon::eval
