#pragma once
// A stable LSD radix sort by a 64-bit key, one pass per byte of the key that not every element shares. The
// keys canyon sorts (voxel keys, packed leaf keys, float bits) differ in a few bytes only, so the few
// hundred to tens of thousands of elements of a ring or a scan sort in a handful of linear passes rather than
// std::sort's n log n comparisons. Stable: equal keys keep their input order, so elements that arrive in
// index order come out ordered by (key, index).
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
  // A few dozen elements: insertion, cheaper than clearing the counts.
  constexpr std::size_t kInsertion = 48;
  if (n <= kInsertion) {
    for (std::size_t i = 1; i < n; ++i) {
      const T e = v[i];
      const uint64_t k = key(e);
      std::size_t j = i;
      for (; j > 0 && key(v[j - 1]) > k; --j) v[j] = v[j - 1];
      v[j] = e;
    }
    return;
  }
  // The bytes in which some key differs from the first: only those are counted and passed over.
  const uint64_t first = key(v[0]);
  uint64_t differs = 0;
  for (const T& e : v) differs |= key(e) ^ first;
  int bytes[8], passes = 0;
  for (int b = 0; b < 8; ++b) {
    if ((differs >> (8 * b)) & 0xff) bytes[passes++] = b;
  }
  std::array<std::array<uint32_t, 256>, 8> count;
  for (int p = 0; p < passes; ++p) count[std::size_t(p)].fill(0);
  for (const T& e : v) {
    const uint64_t k = key(e);
    for (int p = 0; p < passes; ++p) ++count[std::size_t(p)][(k >> (8 * bytes[p])) & 0xff];
  }
  scratch.resize(n);
  for (int p = 0; p < passes; ++p) {
    std::array<uint32_t, 256>& c = count[std::size_t(p)];
    uint32_t sum = 0;
    for (uint32_t& m : c) {
      const uint32_t here = m;
      m = sum;
      sum += here;
    }
    const int shift = 8 * bytes[p];
    for (const T& e : v) scratch[c[(key(e) >> shift) & 0xff]++] = e;
    v.swap(scratch);
  }
}

}  // namespace canyon
