#pragma once
// A stable LSD radix sort by a 64-bit key, one pass per byte of the key that not every element shares. The
// keys canyon sorts (voxel keys, packed leaf keys, float bits) differ in a few bytes only, so the few
// hundred to tens of thousands of elements of a ring or a scan sort in a handful of linear passes rather than
// std::sort's n log n comparisons. Stable: equal keys keep their input order, so elements that arrive in
// index order come out ordered by (key, index).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace canyon {

// Sorts `v` (fewer than 2^32 elements) by key(element), a uint64_t; `scratch` is a buffer the caller keeps.
template <typename T, typename Key>
void radix_sort(std::vector<T>& v, std::vector<T>& scratch, Key key) {
  const std::size_t n = v.size();
  if (n < 2) return;
  std::array<std::array<uint32_t, 256>, 8> count{};
  for (const T& e : v) {
    const uint64_t k = key(e);
    for (int b = 0; b < 8; ++b) ++count[std::size_t(b)][(k >> (8 * b)) & 0xff];
  }
  scratch.resize(n);
  for (int b = 0; b < 8; ++b) {
    std::array<uint32_t, 256>& c = count[std::size_t(b)];
    if (std::any_of(c.begin(), c.end(), [&](uint32_t m) { return m == n; })) continue;  // one value: no pass
    uint32_t sum = 0;
    for (uint32_t& m : c) {
      const uint32_t here = m;
      m = sum;
      sum += here;
    }
    for (const T& e : v) scratch[c[(key(e) >> (8 * b)) & 0xff]++] = e;
    v.swap(scratch);
  }
}

}  // namespace canyon
