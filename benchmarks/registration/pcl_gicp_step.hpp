#pragma once
// One new frame through pcl::GeneralizedIterativeClosestPoint<PointXYZ, PointXYZ>, the way a PCL odometry
// does it: pcl::VoxelGrid, then align(), which builds the new frame's k-d tree and covariances and
// optimises against the previous frame (whose tree and covariances it keeps from the first align()).
//
// The interface holds no Eigen or PCL type: this file's implementation is compiled with the flags Debian
// built PCL with, the rest of the benchmark with canyon's (AVX2), and Eigen objects must not cross between.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace canyon::bench {

using RowMajorPose = std::array<double, 16>;  // a 4x4 T_target_source, row by row

struct PclGicpSettings {
  float leaf = 0.25f;               // VoxelGrid leaf, m
  int k = 10;                       // setCorrespondenceRandomness: neighbours per covariance
  double max_correspondence = 1.0;  // setMaxCorrespondenceDistance, m
};

struct PclGicpStep {
  double voxel_grid_ms = 0, align_ms = 0, total_ms = 0;
  std::size_t points = 0;  // after the voxel grid
  bool converged = false;
  RowMajorPose T_target_source{};
};

class PclGicp {
 public:
  explicit PclGicp(const PclGicpSettings& settings);
  ~PclGicp();
  // The previous frame, as x y z triples. Its tree and covariances are built by the next step().
  void set_target(const std::vector<float>& xyz);
  // The new frame, as x y z triples, registered to the target from `guess`. The target is kept.
  PclGicpStep step(const std::vector<float>& xyz, const RowMajorPose& guess);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace canyon::bench
