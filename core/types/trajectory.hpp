#pragma once
// A trajectory: T_world_frame for each frame, with the frame's stamp in seconds.
#include <Eigen/Geometry>
#include <vector>

namespace canyon {

struct Trajectory {
  std::vector<double> stamps;
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> poses;

  std::size_t size() const { return poses.size(); }
  bool empty() const { return poses.empty(); }
  void push_back(double stamp, const Eigen::Isometry3d& pose) {
    stamps.push_back(stamp);
    poses.push_back(pose);
  }
};

}  // namespace canyon
