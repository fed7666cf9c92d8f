#pragma once
// What the PCL peers share: x y z triples into a pcl::VoxelGrid, poses in and out of PCL's Matrix4f, and a
// millisecond clock. Included only by the files compiled at PCL's ISA (pcl_gicp_step.cpp, pcl_ndt_step.cpp).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <chrono>
#include <vector>

#include "benchmarks/registration/pcl_gicp_step.hpp"

namespace canyon::bench {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;

double ms_since(std::chrono::steady_clock::time_point t);
PclCloud::Ptr voxel_grid(const std::vector<float>& xyz, float leaf);
Eigen::Matrix4f to_pcl_pose(const RowMajorPose& pose);
RowMajorPose from_pcl_pose(const Eigen::Matrix4f& pose);

}  // namespace canyon::bench
