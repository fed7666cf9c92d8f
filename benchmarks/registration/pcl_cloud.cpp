#include "benchmarks/registration/pcl_cloud.hpp"

#include <pcl/filters/voxel_grid.h>

namespace canyon::bench {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

PclCloud::Ptr voxel_grid(const std::vector<float>& xyz, float leaf) {
  auto raw = pcl::make_shared<PclCloud>();
  raw->reserve(xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) raw->push_back(pcl::PointXYZ(xyz[i], xyz[i + 1], xyz[i + 2]));
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(raw);
  auto out = pcl::make_shared<PclCloud>();
  grid.filter(*out);
  return out;
}

Eigen::Matrix4f to_pcl_pose(const RowMajorPose& pose) {
  Eigen::Matrix4f m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = float(pose[4 * r + c]);
  return m;
}

RowMajorPose from_pcl_pose(const Eigen::Matrix4f& pose) {
  RowMajorPose out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[4 * r + c] = pose(r, c);
  return out;
}

}  // namespace canyon::bench
