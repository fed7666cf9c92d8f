#pragma once
// The Gaussian voxel map of VGICP: per voxel the mean of its points and the mean of their covariances
// (Koide et al. 2021, Eq. 4 and 5), in voxel-key order, with a hash from key to voxel for lookups.
#include <cstdint>
#include <vector>

#include <tsl/robin_map.h>

#include "core/types/point_cloud.hpp"

namespace canyon::cpu {

struct GaussianVoxelMap {
  float resolution = 1.0f;
  std::vector<uint64_t> keys;
  std::vector<Vec3f> means;
  std::vector<Sym3f> covariances;
  std::vector<uint32_t> counts;
  tsl::robin_map<uint64_t, uint32_t> index;

  std::size_t size() const { return keys.size(); }
  // The voxel of `key`, or -1.
  int64_t find(uint64_t key) const {
    const auto it = index.find(key);
    return it == index.end() ? -1 : int64_t(it->second);
  }
};

// `cloud` must carry covariances.
GaussianVoxelMap build_voxel_map(const PointCloud& cloud, float resolution, int threads);

}  // namespace canyon::cpu
