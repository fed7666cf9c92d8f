#include "cpu/group_by_voxel.hpp"

#include <algorithm>

namespace canyon::cpu {

void group_by_voxel(VoxelScratch& s) {
  const std::vector<uint64_t>& point_keys = s.keys;
  VoxelGrouping& g = s.grouping;
  auto& slot_of = s.slot_of;
  auto& slots = s.slots;
  auto& rank = s.rank;
  slot_of.clear();
  slot_of.reserve(point_keys.size() / 4);
  slots.clear();
  g.voxel_of.resize(point_keys.size());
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
  rank.resize(slots.size());
  g.keys.resize(slots.size());
  for (uint32_t r = 0; r < slots.size(); ++r) {
    g.keys[r] = slots[r].first;
    rank[slots[r].second] = r;
  }
  for (auto& v : g.voxel_of) {
    if (v != kNoVoxel) v = rank[v];
  }
}

}  // namespace canyon::cpu
