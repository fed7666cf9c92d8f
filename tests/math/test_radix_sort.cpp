// The radix sort against std::stable_sort: keys that differ in a few bytes (voxel-like), in all eight, ties
// (stability), sorted and reversed input, and small sizes on both sides of the insertion sort's limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "core/math/radix_sort.hpp"

namespace canyon {
namespace {

using Item = std::pair<uint64_t, uint32_t>;  // (key, input position)

void expect_stable_sort_order(std::vector<uint64_t> keys) {
  std::vector<Item> items, scratch;
  for (std::size_t i = 0; i < keys.size(); ++i) items.push_back({keys[i], uint32_t(i)});
  std::vector<Item> want = items;
  std::stable_sort(want.begin(), want.end(), [](const Item& a, const Item& b) { return a.first < b.first; });
  radix_sort(items, scratch, [](const Item& e) { return e.first; });
  EXPECT_EQ(items, want);
}

TEST(RadixSort, EqualsStableSort) {
  std::mt19937_64 rng(3);
  std::vector<uint64_t> voxel_like, wide, ties;
  for (int i = 0; i < 20000; ++i) {
    voxel_like.push_back((uint64_t(rng() % 300 + 1000) << 42) | (uint64_t(rng() % 300 + 5000) << 21) | (rng() % 40));
    wide.push_back(rng());
    ties.push_back(rng() % 7 << 56 | rng() % 3);
  }
  expect_stable_sort_order(voxel_like);
  expect_stable_sort_order(wide);
  expect_stable_sort_order(ties);
  std::vector<uint64_t> sorted = wide, reversed = wide;
  std::sort(sorted.begin(), sorted.end());
  std::sort(reversed.rbegin(), reversed.rend());
  expect_stable_sort_order(sorted);
  expect_stable_sort_order(reversed);
  expect_stable_sort_order(std::vector<uint64_t>(500, 42));  // one key: no pass at all
}

TEST(RadixSort, TinyInputs) {
  std::mt19937_64 rng(5);
  for (std::size_t n : {3, 17, 48, 49, 64}) {  // insertion up to 48, counting above
    std::vector<uint64_t> keys;
    for (std::size_t i = 0; i < n; ++i) keys.push_back(rng() % 5 << 40 | rng() % 3);
    expect_stable_sort_order(keys);
  }
  expect_stable_sort_order({});
  expect_stable_sort_order({5});
  expect_stable_sort_order({~uint64_t(0), 0});
  expect_stable_sort_order({1, 1});
}

}  // namespace
}  // namespace canyon
