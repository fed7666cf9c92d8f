#include "benchmarks/registration/pcl_ndt_step.hpp"

#include <pcl/registration/ndt.h>

#include "benchmarks/registration/pcl_cloud.hpp"

namespace canyon::bench {

struct PclNdt::Impl {
  PclNdtSettings settings;
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
  PclCloud::Ptr target;
};

PclNdt::PclNdt(const PclNdtSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->ndt.setResolution(float(settings.resolution));
  impl_->ndt.setStepSize(settings.step_size);
  impl_->ndt.setTransformationEpsilon(settings.transformation_epsilon);
  impl_->ndt.setMaximumIterations(settings.max_iterations);
}

PclNdt::~PclNdt() = default;

void PclNdt::set_target(const std::vector<float>& xyz) {
  impl_->target = voxel_grid(xyz, impl_->settings.leaf);
  impl_->ndt.setInputTarget(impl_->target);
}

PclNdtStep PclNdt::step(const std::vector<float>& xyz, const RowMajorPose& guess, bool keep_target) {
  PclNdtStep out;
  const auto start = std::chrono::steady_clock::now();
  const PclCloud::Ptr cloud = voxel_grid(xyz, impl_->settings.leaf);
  out.voxel_grid_ms = ms_since(start);
  const auto align_start = std::chrono::steady_clock::now();
  impl_->ndt.setInputSource(cloud);
  PclCloud aligned;
  impl_->ndt.align(aligned, to_pcl_pose(guess));
  out.align_ms = ms_since(align_start);
  const auto target_start = std::chrono::steady_clock::now();
  impl_->ndt.setInputTarget(cloud);
  out.target_ms = ms_since(target_start);
  out.total_ms = ms_since(start);
  out.iterations = impl_->ndt.getFinalNumIteration();
  out.T_target_source = from_pcl_pose(impl_->ndt.getFinalTransformation());
  if (keep_target) impl_->ndt.setInputTarget(impl_->target);
  return out;
}

}  // namespace canyon::bench
