#include "benchmarks/registration/pcl_ndt_step.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/ndt.h>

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

struct PclNdt::Impl {
  PclNdtSettings settings;
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
  Cloud::Ptr target;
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
  const Cloud::Ptr cloud = voxel_grid(xyz, impl_->settings.leaf);
  out.voxel_grid_ms = ms_since(start);
  const auto align_start = std::chrono::steady_clock::now();
  Eigen::Matrix4f guess_f;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) guess_f(r, c) = float(guess[4 * r + c]);
  impl_->ndt.setInputSource(cloud);
  Cloud aligned;
  impl_->ndt.align(aligned, guess_f);
  out.align_ms = ms_since(align_start);
  const auto target_start = std::chrono::steady_clock::now();
  impl_->ndt.setInputTarget(cloud);
  out.target_ms = ms_since(target_start);
  out.total_ms = ms_since(start);
  out.iterations = impl_->ndt.getFinalNumIteration();
  const Eigen::Matrix4f T = impl_->ndt.getFinalTransformation();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.T_target_source[4 * r + c] = T(r, c);
  if (keep_target) impl_->ndt.setInputTarget(impl_->target);
  return out;
}

}  // namespace canyon::bench
