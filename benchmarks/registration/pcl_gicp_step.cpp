#include "benchmarks/registration/pcl_gicp_step.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include <chrono>

namespace canyon::bench {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

Cloud::Ptr voxel_grid(const std::vector<float>& xyz, float leaf) {
  auto raw = pcl::make_shared<Cloud>();
  raw->reserve(xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) raw->push_back(pcl::PointXYZ(xyz[i], xyz[i + 1], xyz[i + 2]));
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(raw);
  auto out = pcl::make_shared<Cloud>();
  grid.filter(*out);
  return out;
}

}  // namespace

struct PclGicp::Impl {
  PclGicpSettings settings;
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
};

PclGicp::PclGicp(const PclGicpSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->gicp.setCorrespondenceRandomness(settings.k);
  impl_->gicp.setMaxCorrespondenceDistance(settings.max_correspondence);
}

PclGicp::~PclGicp() = default;

void PclGicp::set_target(const std::vector<float>& xyz) {
  impl_->gicp.setInputTarget(voxel_grid(xyz, impl_->settings.leaf));
}

PclGicpStep PclGicp::step(const std::vector<float>& xyz, const RowMajorPose& guess) {
  PclGicpStep out;
  const auto start = std::chrono::steady_clock::now();
  const Cloud::Ptr cloud = voxel_grid(xyz, impl_->settings.leaf);
  out.voxel_grid_ms = ms_since(start);
  const auto align_start = std::chrono::steady_clock::now();
  Eigen::Matrix4f guess_f;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) guess_f(r, c) = float(guess[4 * r + c]);
  impl_->gicp.setInputSource(cloud);
  Cloud aligned;
  impl_->gicp.align(aligned, guess_f);
  out.align_ms = ms_since(align_start);
  out.total_ms = ms_since(start);
  out.points = cloud->size();
  out.converged = impl_->gicp.hasConverged();
  const Eigen::Matrix4f T = impl_->gicp.getFinalTransformation();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.T_target_source[4 * r + c] = T(r, c);
  return out;
}

}  // namespace canyon::bench
