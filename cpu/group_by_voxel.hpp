#pragma once
// Points grouped by voxel: the occupied voxels in key order (the order every backend shares) and, for
// each point, the rank of its voxel. A hash pass over the points and a sort of the (far fewer) voxels is
// several times cheaper than sorting the points themselves.
//
// Its buffers (VoxelScratch) stay with the calling thread from call to call, so grouping a frame's scan asks
// the heap for nothing once scans stop growing. Downsampling and voxel maps keep one each: their point counts
// differ tenfold, and a hash table sized for the larger would slow the smaller. Each hands its parallel loops a
// reference from a function: inside an OpenMP region, a thread_local's own name means each worker's copy.
#include <cstdint>
#include <utility>
#include <vector>

#include <tsl/robin_map.h>

#include "core/math/vec.hpp"
#include "core/math/voxel_key.hpp"

namespace canyon::cpu {

constexpr uint32_t kNoVoxel = ~uint32_t(0);

struct VoxelGrouping {
  std::vector<uint64_t> keys;      // occupied voxels, ascending
  std::vector<uint32_t> voxel_of;  // per point: index into keys, or kNoVoxel for kInvalidVoxelKey
};

// What downsampling and voxel maps compute per point and per voxel on their way to the result.
struct VoxelScratch {
  std::vector<uint64_t> keys;  // per point
  VoxelGrouping grouping;
  std::vector<Vec3d> sums;     // per voxel
  std::vector<Sym3d> moments;  // per voxel: covariance sums (VGICP) or scatter (NDT)
  std::vector<uint32_t> counts;
  std::vector<double> time_sums;  // per voxel, downsampling a sweep with point times
  // group_by_voxel's own
  tsl::robin_map<uint64_t, uint32_t, VoxelKeyHash> slot_of;
  std::vector<std::pair<uint64_t, uint32_t>> slots;  // (key, slot) in order of first appearance
  std::vector<uint32_t> rank;
};

// Groups s.keys into s.grouping.
void group_by_voxel(VoxelScratch& s);

}  // namespace canyon::cpu
