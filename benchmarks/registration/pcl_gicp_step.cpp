#include "benchmarks/registration/pcl_gicp_step.hpp"

#include <pcl/registration/gicp.h>

#include "benchmarks/registration/pcl_cloud.hpp"

namespace canyon::bench {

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
  const PclCloud::Ptr cloud = voxel_grid(xyz, impl_->settings.leaf);
  out.voxel_grid_ms = ms_since(start);
  const auto align_start = std::chrono::steady_clock::now();
  impl_->gicp.setInputSource(cloud);
  PclCloud aligned;
  impl_->gicp.align(aligned, to_pcl_pose(guess));
  out.align_ms = ms_since(align_start);
  out.total_ms = ms_since(start);
  out.points = cloud->size();
  out.converged = impl_->gicp.hasConverged();
  out.T_target_source = from_pcl_pose(impl_->gicp.getFinalTransformation());
  return out;
}

}  // namespace canyon::bench
