#include "cpu/group_by_voxel.hpp"

#include <algorithm>

#include "core/math/radix_sort.hpp"

namespace canyon::cpu {
namespace {

// Below this many points one thread groups them: the cut costs more than it saves.
constexpr std::size_t kMinPointsPerRange = 8192;
// Sampled keys a range: enough that the quantiles split the points within a few percent.
constexpr std::size_t kSamplesPerRange = 64;

// Cuts the valid keys into `count` ranges at quantiles of an evenly spaced sample; a range may be empty
// where one voxel holds many points.
void cut_key_ranges(const std::vector<uint64_t>& keys, std::size_t count, VoxelScratch& s) {
  s.ranges.resize(count);
  s.ranges.front().first = 0;
  s.ranges.back().last = kInvalidVoxelKey;
  if (count == 1) return;
  const std::size_t stride = std::max<std::size_t>(1, keys.size() / (kSamplesPerRange * count));
  s.sample.clear();
  for (std::size_t i = 0; i < keys.size(); i += stride) {
    if (keys[i] != kInvalidVoxelKey) s.sample.push_back(keys[i]);
  }
  std::sort(s.sample.begin(), s.sample.end());
  for (std::size_t r = 1; r < count; ++r) {
    const uint64_t cut = s.sample.empty() ? kInvalidVoxelKey : s.sample[s.sample.size() * r / count];
    s.ranges[r - 1].last = cut;
    s.ranges[r].first = cut;
  }
}

// One range's voxels, in order of first appearance, and each of its points' slot.
void hash_range(const std::vector<uint64_t>& keys, VoxelRange& range, std::vector<uint32_t>& voxel_of) {
  range.slot_of.clear();
  range.slots.clear();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const uint64_t key = keys[i];
    if (key < range.first || key >= range.last) continue;
    const auto [it, inserted] = range.slot_of.try_emplace(key, uint32_t(range.slots.size()));
    if (inserted) range.slots.emplace_back(key, uint32_t(range.slots.size()));
    voxel_of[i] = it->second;
  }
  // Keys are distinct: the radix sort's order is std::sort's.
  radix_sort(range.slots, range.sort_scratch, [](const std::pair<uint64_t, uint32_t>& e) { return e.first; });
}

}  // namespace

void group_by_voxel(VoxelScratch& s, int threads) {
  const std::vector<uint64_t>& keys = s.keys;
  VoxelGrouping& g = s.grouping;
  const std::size_t count =
      std::clamp<std::size_t>(keys.size() / kMinPointsPerRange, 1, std::size_t(std::max(threads, 1)));
  cut_key_ranges(keys, count, s);
  g.voxel_of.assign(keys.size(), kNoVoxel);
  const int64_t n = int64_t(keys.size());
  // Each range's voxels follow the previous range's: offsets[r] is the rank of range r's first voxel.
  std::vector<uint32_t>& offsets = s.offsets;
  offsets.assign(count + 1, 0);
  const int64_t ranges = int64_t(count);
#pragma omp parallel num_threads(int(count))
  {
#pragma omp for schedule(static, 1)
    for (int64_t r = 0; r < ranges; ++r) {
      hash_range(keys, s.ranges[std::size_t(r)], g.voxel_of);
      offsets[std::size_t(r) + 1] = uint32_t(s.ranges[std::size_t(r)].slots.size());
    }
#pragma omp single
    {
      for (std::size_t q = 0; q < count; ++q) offsets[q + 1] += offsets[q];
      g.keys.resize(offsets[count]);
    }
#pragma omp for schedule(static, 1)
    for (int64_t r = 0; r < ranges; ++r) {
      VoxelRange& range = s.ranges[std::size_t(r)];
      const uint32_t first = offsets[std::size_t(r)];
      range.rank.resize(range.slots.size());
      for (uint32_t i = 0; i < range.slots.size(); ++i) {
        g.keys[first + i] = range.slots[i].first;
        range.rank[range.slots[i].second] = first + i;
      }
    }
#pragma omp for schedule(static)
    for (int64_t i = 0; i < n; ++i) {
      const uint64_t key = keys[std::size_t(i)];
      if (key == kInvalidVoxelKey) continue;
      std::size_t q = 0;
      while (key >= s.ranges[q].last) ++q;
      g.voxel_of[std::size_t(i)] = s.ranges[q].rank[g.voxel_of[std::size_t(i)]];
    }
  }
}

}  // namespace canyon::cpu
