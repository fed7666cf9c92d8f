#include "cpu/group_by_voxel.hpp"

#include <algorithm>
#include <tsl/robin_map.h>

#include "core/math/voxel_key.hpp"
#include "cpu/voxel_map.hpp"

namespace canyon::cpu {

VoxelGrouping group_by_voxel(const std::vector<uint64_t>& point_keys) {
  VoxelGrouping g;
  g.voxel_of.resize(point_keys.size());
  tsl::robin_map<uint64_t, uint32_t, VoxelKeyHash> slot_of;
  slot_of.reserve(point_keys.size() / 4);
  std::vector<std::pair<uint64_t, uint32_t>> slots;  // (key, slot) in order of first appearance
  for (std::size_t i = 0; i < point_keys.size(); ++i) {
    const uint64_t key = point_keys[i];
    if (key == kInvalidVoxelKey) {
      g.voxel_of[i] = kNoVoxel;
      continue;
    }
    const auto [it, inserted] = slot_of.try_emplace(key, uint32_t(slots.size()));
    if (inserted) slots.emplace_back(key, uint32_t(slots.size()));
    g.voxel_of[i] = it->second;
  }
  std::sort(slots.begin(), slots.end());
  std::vector<uint32_t> rank(slots.size());
  g.keys.resize(slots.size());
  for (uint32_t r = 0; r < slots.size(); ++r) {
    g.keys[r] = slots[r].first;
    rank[slots[r].second] = r;
  }
  for (auto& v : g.voxel_of) {
    if (v != kNoVoxel) v = rank[v];
  }
  return g;
}

}  // namespace canyon::cpu
