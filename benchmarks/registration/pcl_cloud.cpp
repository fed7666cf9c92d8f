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

}  // namespace canyon::bench
