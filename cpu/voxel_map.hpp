#pragma once
// A voxel map of normal distributions, in voxel-key order, with a hash from key to voxel for lookups.
// VGICP's: per voxel the mean of its points and the mean of their covariances (Koide et al. 2021, Eq. 4
// and 5). NDT's: per voxel the mean and the inverse of the points' inflated sample covariance
// (core/math/ndt_voxel.hpp); voxels the score must skip stay in the arrays with a zero inverse, out of the hash.
#include <cstdint>
#include <vector>

#include <tsl/robin_map.h>

#include "core/math/voxel_key.hpp"

#include "core/math/ndt_voxel.hpp"
#include "core/math/rigid.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon::cpu {

struct GaussianVoxelMap {
  float resolution = 1.0f;
  std::vector<uint64_t> keys;
  std::vector<Vec3f> means;
  std::vector<Sym3f> covariances;  // VGICP: mean covariance; NDT: inverse covariance
  std::vector<uint32_t> counts;
  tsl::robin_map<uint64_t, uint32_t, VoxelKeyHash> index;

  std::size_t size() const { return keys.size(); }
  // The voxel of `key`, or -1.
  int64_t find(uint64_t key) const {
    const auto it = index.find(key);
    return it == index.end() ? -1 : int64_t(it->second);
  }
};

// Clouds moved into the map's frame: read in place, point by point, rather than copied into one cloud first.
struct PlacedCloud {
  const PointCloud* cloud;
  Rigidf T_map_cloud;
};

// The clouds must carry covariances.
GaussianVoxelMap build_voxel_map(const std::vector<PlacedCloud>& clouds, float resolution, int threads);
GaussianVoxelMap build_ndt_voxel_map(const std::vector<PlacedCloud>& clouds, float resolution,
                                     const NdtVoxelParams& params, int threads);

}  // namespace canyon::cpu
