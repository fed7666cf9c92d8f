#pragma once
// Voxel coordinates and their 64-bit key. The key orders voxels lexicographically by (x, y, z), so a sort
// by key gives every backend the same voxel order, and it is a bijection for |coordinate| < 2^20 voxels
// (262 km at a 0.25 m leaf).
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "core/math/vec.hpp"

namespace canyon {

struct VoxelCoord {
  int32_t x, y, z;
};

constexpr int32_t kVoxelCoordOffset = 1 << 20;
constexpr uint64_t kInvalidVoxelKey = ~uint64_t(0);

// floor() for |x| < 2^31 without a libm call (baseline x86-64 has no SSE4.1 rounding instruction).
// Values beyond the voxel range map to INT32_MIN, which voxel_coord_in_range rejects.
CANYON_HD int32_t floor_to_int(float x) {
  if (!(x > -2e9f && x < 2e9f)) return INT32_MIN;
  const int32_t i = int32_t(x);
  return i - (x < float(i) ? 1 : 0);
}

CANYON_HD VoxelCoord voxel_coord(Vec3f p, float inv_resolution) {
  return {floor_to_int(p.x * inv_resolution), floor_to_int(p.y * inv_resolution), floor_to_int(p.z * inv_resolution)};
}

CANYON_HD bool voxel_coord_in_range(VoxelCoord c) {
  return c.x > -kVoxelCoordOffset && c.x < kVoxelCoordOffset && c.y > -kVoxelCoordOffset &&
         c.y < kVoxelCoordOffset && c.z > -kVoxelCoordOffset && c.z < kVoxelCoordOffset;
}

CANYON_HD uint64_t voxel_key(VoxelCoord c) {
  if (!voxel_coord_in_range(c)) return kInvalidVoxelKey;
  return (uint64_t(c.x + kVoxelCoordOffset) << 42) | (uint64_t(c.y + kVoxelCoordOffset) << 21) |
         uint64_t(c.z + kVoxelCoordOffset);
}

CANYON_HD uint64_t voxel_key(Vec3f p, float inv_resolution) { return voxel_key(voxel_coord(p, inv_resolution)); }

// Neighbour voxel offsets: the first 1, 7 (faces) or 27 (full cube) entries.
CANYON_HD VoxelCoord voxel_neighbor_offset(int i) {
  if (i == 0) return {0, 0, 0};
  if (i < 7) {
    const int axis = (i - 1) / 2;
    const int sign = (i - 1) % 2 == 0 ? -1 : 1;
    return {axis == 0 ? sign : 0, axis == 1 ? sign : 0, axis == 2 ? sign : 0};
  }
  // The remaining 20: every offset in {-1,0,1}^3 with two or three non-zero components, in a fixed order.
  int n = 6;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
        if (nonzero < 2) continue;
        if (++n == i) return {dx, dy, dz};
      }
  return {0, 0, 0};
}

CANYON_HD VoxelCoord operator+(VoxelCoord a, VoxelCoord b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

}  // namespace canyon

namespace canyon {

// The offsets a correspondence search visits, built once per search and passed by value to the kernels.
struct NeighborOffsets {
  VoxelCoord offset[27];
  int count;
};

// Offsets first .. count-1 of the fixed order above (first = 1 leaves out the point's own voxel).
inline NeighborOffsets make_neighbor_offsets(int count, int first = 0) {
  NeighborOffsets n{};
  n.count = count - first;
  for (int i = first; i < count; ++i) n.offset[i - first] = voxel_neighbor_offset(i);
  return n;
}

// For hash maps of voxel keys. std::hash of an integer is the identity, and robin_map takes its low bits:
// for packed voxel keys those are the z coordinate alone. A 64-bit finaliser (MurmurHash3's fmix64) spreads
// every coordinate over the table.
struct VoxelKeyHash {
  size_t operator()(uint64_t k) const {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    k *= 0xc4ceb9fe1a85ec53ULL;
    k ^= k >> 33;
    return size_t(k);
  }
};

}  // namespace canyon
