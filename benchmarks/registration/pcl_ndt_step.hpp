#pragma once
// One new frame through pcl::NormalDistributionsTransform<PointXYZ, PointXYZ> (PCL 1.13), the way a PCL
// odometry does it: pcl::VoxelGrid, align() against the previous frame's voxel distributions, then the new
// frame becomes the target (setInputTarget builds its voxel grid). Like pcl_gicp_step.hpp, the interface
// holds no Eigen or PCL type, since the implementation is compiled at PCL's ISA.
#include <memory>
#include <vector>

#include "benchmarks/registration/pcl_gicp_step.hpp"

namespace canyon::bench {

struct PclNdtSettings {
  float leaf = 0.25f;
  double resolution = 1.0;
  double step_size = 0.1;
  double transformation_epsilon = 1e-4;  // PCL 1.13 stops after one step at its usual 0.01 (README)
  int max_iterations = 35;
};

struct PclNdtStep {
  double voxel_grid_ms = 0, align_ms = 0, target_ms = 0, total_ms = 0;
  int iterations = 0;
  RowMajorPose T_target_source{};
};

class PclNdt {
 public:
  explicit PclNdt(const PclNdtSettings& settings);
  ~PclNdt();
  void set_target(const std::vector<float>& xyz);
  // Registers the new frame to the target, then makes it the target (as the next frame would need).
  // keep_target: restore the previous target afterwards, so repeats register the same pair.
  PclNdtStep step(const std::vector<float>& xyz, const RowMajorPose& guess, bool keep_target);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace canyon::bench
