#pragma once
// pcl::NormalDistributionsTransform<PointXYZ, PointXYZ> (PCL 1.13) run on x y z triples, for the test that
// holds canyon's `ndt` to PCL's own result. The interface holds no Eigen or PCL type: the implementation
// is compiled with the flags Debian built PCL with and the test with canyon's (AVX2), and Eigen objects
// must not cross between the two.
#include <array>
#include <vector>

namespace canyon::test {

struct PclNdtSettings {
  double resolution = 1.0;
  double step_size = 0.1;
  double transformation_epsilon = 0.01;
  int max_iterations = 35;
};

struct PclNdtResult {
  std::array<double, 16> T_target_source{};  // row by row
  double transformation_probability = 0.0;   // PCL's score divided by the source's point count
  int iterations = 0;
  bool converged = false;
};

PclNdtResult pcl_ndt(const std::vector<float>& target_xyz, const std::vector<float>& source_xyz,
                     const PclNdtSettings& settings);

}  // namespace canyon::test
