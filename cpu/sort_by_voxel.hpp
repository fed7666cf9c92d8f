#pragma once
// Points grouped by voxel: (key, index) pairs sorted by key and then index, so every run of equal keys is
// one voxel and the voxel order is the key order every backend shares.
#include <cstdint>
#include <vector>

#include "core/math/vec.hpp"

namespace canyon::cpu {

struct KeyedIndex {
  uint64_t key;
  uint32_t index;
};

// keys[i] == kInvalidVoxelKey drops point i. The result holds the surviving points sorted by (key, index).
std::vector<KeyedIndex> sort_by_voxel(const std::vector<uint64_t>& keys, int threads);

// Start offsets of each run of equal keys in `sorted`, plus a final sorted.size().
std::vector<uint32_t> voxel_runs(const std::vector<KeyedIndex>& sorted);

}  // namespace canyon::cpu
