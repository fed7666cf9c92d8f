#pragma once
// The real HDL-32E pair of ../shared/data/fast_gicp_pair and its two reference poses.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "core/types/point_cloud.hpp"

namespace canyon::test {

struct RealPair {
  PointCloud target, source;
  Eigen::Isometry3d fast_gicp_reference;   // relative.txt
  Eigen::Isometry3d small_gicp_reference;  // small_gicp_pair/T_target_source.txt
};

// A 4x4 matrix written as 16 whitespace-separated numbers.
Eigen::Isometry3d read_matrix4(const std::filesystem::path& path);
// Reads the PCD pair (or, with ply = true, the PLY copy) from data_dir().
RealPair load_real_pair(bool ply = false);

}  // namespace canyon::test
