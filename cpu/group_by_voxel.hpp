#pragma once
// Points grouped by voxel: the occupied voxels in key order (the order every backend shares) and, for
// each point, the rank of its voxel. A hash pass over the points and a sort of the (far fewer) voxels is
// several times cheaper than sorting the points themselves.
#include <cstdint>
#include <vector>

namespace canyon::cpu {

constexpr uint32_t kNoVoxel = ~uint32_t(0);

struct VoxelGrouping {
  std::vector<uint64_t> keys;      // occupied voxels, ascending
  std::vector<uint32_t> voxel_of;  // per point: index into keys, or kNoVoxel for kInvalidVoxelKey
};

VoxelGrouping group_by_voxel(const std::vector<uint64_t>& point_keys);

}  // namespace canyon::cpu
