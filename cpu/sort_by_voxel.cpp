#include "cpu/sort_by_voxel.hpp"

#include <algorithm>

#include "core/math/voxel_key.hpp"

namespace canyon::cpu {

std::vector<KeyedIndex> sort_by_voxel(const std::vector<uint64_t>& keys, int threads) {
  (void)threads;
  std::vector<KeyedIndex> out;
  out.reserve(keys.size());
  for (uint32_t i = 0; i < keys.size(); ++i) {
    if (keys[i] != kInvalidVoxelKey) out.push_back({keys[i], i});
  }
  // Least-significant-digit radix sort on the 63-bit key, 11 bits a pass; stable, so equal keys keep
  // ascending indices.
  std::vector<KeyedIndex> tmp(out.size());
  uint64_t all_bits = 0, any_bits = ~uint64_t(0);
  for (const auto& k : out) {
    all_bits |= k.key;
    any_bits &= k.key;
  }
  const uint64_t varying = all_bits ^ any_bits;  // bits that differ between some keys
  for (int shift = 0; shift < 64; shift += 11) {
    if (((varying >> shift) & 0x7FF) == 0) continue;
    uint32_t count[2049] = {0};
    for (const auto& k : out) ++count[((k.key >> shift) & 0x7FF) + 1];
    for (int i = 0; i < 2048; ++i) count[i + 1] += count[i];
    for (const auto& k : out) tmp[count[(k.key >> shift) & 0x7FF]++] = k;
    out.swap(tmp);
  }
  return out;
}

std::vector<uint32_t> voxel_runs(const std::vector<KeyedIndex>& sorted) {
  std::vector<uint32_t> starts;
  for (uint32_t i = 0; i < sorted.size(); ++i) {
    if (i == 0 || sorted[i].key != sorted[i - 1].key) starts.push_back(i);
  }
  starts.push_back(uint32_t(sorted.size()));
  return starts;
}

}  // namespace canyon::cpu
