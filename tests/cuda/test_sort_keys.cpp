// The packed sort keys of cuda/sort_by_voxel.hpp order voxels exactly as voxel_key does, and fall back to
// voxel_key when the extent does not fit. Runs on the host; needs no GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "cuda/sort_by_voxel.hpp"

namespace canyon::cuda {
namespace {

TEST(SortKeys, PackedKeysOrderVoxelsAsVoxelKeyDoes) {
  const float leaf = 0.25f, radius = 120.0f;
  const SortKeys keys = sort_keys_for(radius, 1.0f / leaf);
  ASSERT_GT(keys.bits, 0) << "a 120 m range at 0.25 m fits 32 bits";
  EXPECT_LE(keys.end_bit(), 32);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-radius, radius);
  std::vector<VoxelCoord> cells;
  for (int i = 0; i < 20000; ++i) cells.push_back(voxel_coord(Vec3f{u(rng), u(rng), u(rng)}, 1.0f / leaf));
  cells.push_back(voxel_coord(Vec3f{radius, -radius, radius}, 1.0f / leaf));
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const VoxelCoord a = cells[i - 1], b = cells[i];
    EXPECT_EQ(voxel_key(a) < voxel_key(b), keys(a) < keys(b));
    EXPECT_EQ(voxel_key(a) == voxel_key(b), keys(a) == keys(b));
    EXPECT_LT(keys(a), kInvalidVoxelKey & ((uint64_t(1) << keys.end_bit()) - 1));
  }
}

TEST(SortKeys, UnknownOrHugeExtentsUseVoxelKey) {
  EXPECT_EQ(sort_keys_for(INFINITY, 4.0f).bits, 0);
  EXPECT_EQ(sort_keys_for(1e9f, 4.0f).bits, 0);
  EXPECT_EQ(sort_keys_for(5000.0f, 10.0f).bits, 0);  // 100k cells a side: 3 x 17 bits do not fit 32
  EXPECT_EQ(sort_keys_for(INFINITY, 4.0f).end_bit(), 64);
  const VoxelCoord c{12, -7, 3};
  EXPECT_EQ(SortKeys{}(c), voxel_key(c));
}

}  // namespace
}  // namespace canyon::cuda
