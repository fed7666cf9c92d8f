#pragma once
// One source point against the voxels a VoxelSearch visits around it: the loop body that every voxel-map
// linearisation shares (VGICP's and NDT's, baseline and AVX2 builds alike).
#include <cstdint>

#include "core/math/linear_system.hpp"
#include "core/math/voxel_key.hpp"
#include "core/math/voxel_search.hpp"
#include "cpu/voxel_map.hpp"

namespace canyon::cpu {

// Point i moved by T, against each visited voxel (with a distance bound, only those whose means lie within
// it). prepare(i, moved) computes once what the point brings to all its voxels; add(point, v, acc) adds one
// pair.
template <typename Prepare, typename Add>
inline void add_voxel_pairs(const GaussianVoxelMap& map, float inv_resolution, const PointCloud& source,
                            const Rigidf& T, const VoxelSearch& search, int64_t i, const Prepare& prepare,
                            const Add& add, LinearSystem6& acc) {
  const Vec3f moved = apply(T, source.points[i]);
  const VoxelCoord c = voxel_coord(moved, inv_resolution);
  bool prepared = false;
  decltype(prepare(i, moved)) point{};
  for (int o = 0; o < search.offsets.count; ++o) {
    const int64_t v = map.find(voxel_key(c + search.offsets.offset[o]));
    if (v < 0 || !(squared_norm(moved - map.means[v]) <= search.max_squared_distance)) continue;
    if (!prepared) point = prepare(i, moved), prepared = true;
    add(point, uint32_t(v), acc);
  }
}

}  // namespace canyon::cpu
