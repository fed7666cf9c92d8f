#pragma once
// What the OpenMP backend keeps behind the BackendCloud / BackendTarget handles.
#include <memory>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/search/kdtree.hpp"
#include "cpu/voxel_map.hpp"

namespace canyon::cpu {

class CpuCloud final : public BackendCloud {
 public:
  explicit CpuCloud(PointCloud c) : cloud(std::make_shared<PointCloud>(std::move(c))) {}
  std::size_t size() const override { return cloud->size(); }
  bool has_covariances() const override { return cloud->has_covariances(); }
  std::shared_ptr<PointCloud> cloud;   // positions, covariances once estimated, and a sweep's point times
  std::shared_ptr<const KdTree> tree;  // over cloud->points, built for the covariances and reused by targets
};

class CpuKdTreeTarget final : public BackendTarget {
 public:
  CpuKdTreeTarget(std::shared_ptr<const PointCloud> c, std::shared_ptr<const KdTree> t)
      : cloud(std::move(c)), tree(std::move(t)) {}
  std::size_t size() const override { return cloud->size(); }
  std::shared_ptr<const PointCloud> cloud;
  std::shared_ptr<const KdTree> tree;
};

class CpuVoxelMapTarget final : public BackendTarget {
 public:
  CpuVoxelMapTarget(GaussianVoxelMap m, bool n) : map(std::move(m)), ndt(n) {}
  std::size_t size() const override { return map.size(); }
  GaussianVoxelMap map;
  bool ndt;  // NDT statistics (inverse covariances) rather than VGICP's
};

}  // namespace canyon::cpu
