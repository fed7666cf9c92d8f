#pragma once
// What the OpenMP backend keeps behind the BackendCloud / BackendTarget handles.
#include <memory>
#include <vector>

#include "core/backend/backend.hpp"
#include "cpu/kdtree.hpp"
#include "cpu/voxel_map.hpp"

namespace canyon::cpu {

class CpuCloud final : public BackendCloud {
 public:
  explicit CpuCloud(PointCloud c) : cloud(std::move(c)) {}
  std::size_t size() const override { return cloud.size(); }
  bool has_covariances() const override { return cloud.has_covariances(); }
  PointCloud cloud;  // positions and covariances only
};

class CpuKdTreeTarget final : public BackendTarget {
 public:
  explicit CpuKdTreeTarget(PointCloud c) : cloud(std::move(c)), tree(cloud.points) {}
  std::size_t size() const override { return cloud.size(); }
  PointCloud cloud;
  KdTree tree;
};

class CpuVoxelMapTarget final : public BackendTarget {
 public:
  explicit CpuVoxelMapTarget(GaussianVoxelMap m) : map(std::move(m)) {}
  std::size_t size() const override { return map.size(); }
  GaussianVoxelMap map;
};

}  // namespace canyon::cpu
