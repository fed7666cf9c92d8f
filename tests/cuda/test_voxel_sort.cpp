// The voxel sort on the GPU (cuda/sort_by_voxel.hpp) against std::stable_sort on the host, at sizes on both
// sides of each block-sort capacity and of the switch to the device-wide sort: the same keys and the same
// indices, with ties (equal keys keep their input order) and invalid keys (last).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "cuda/check.hpp"
#include "cuda/sort_by_voxel.hpp"
#include "tests/cuda/cuda_test_support.hpp"

namespace canyon::cuda {
namespace {

struct Pairs {
  std::vector<uint64_t> keys;
  std::vector<uint32_t> indices;
};

// Keys from a few hundred packed voxels below end_bit (many ties), one in twenty invalid, and the indices
// shuffled so that stability shows in the output.
Pairs random_pairs(std::size_t n, int end_bit, unsigned seed) {
  std::mt19937 rng(seed);
  const uint64_t top = uint64_t(1) << (end_bit - 1);
  std::uniform_int_distribution<uint64_t> voxel(0, 400);
  Pairs p;
  for (std::size_t i = 0; i < n; ++i) {
    p.keys.push_back(rng() % 20 == 0 ? kInvalidVoxelKey : (voxel(rng) * 7919) % top);
  }
  p.indices.resize(n);
  std::iota(p.indices.begin(), p.indices.end(), 0u);
  std::shuffle(p.indices.begin(), p.indices.end(), rng);
  return p;
}

Pairs host_sorted(const Pairs& in, int end_bit) {
  const uint64_t mask = end_bit >= 64 ? ~uint64_t(0) : (uint64_t(1) << end_bit) - 1;
  std::vector<std::size_t> order(in.keys.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return (in.keys[a] & mask) < (in.keys[b] & mask); });
  Pairs out;
  for (std::size_t i : order) {
    out.keys.push_back(in.keys[i]);
    out.indices.push_back(in.indices[i]);
  }
  return out;
}

Pairs device_sorted(const std::shared_ptr<DeviceContext>& ctx, const Pairs& in, int end_bit) {
  const std::size_t n = in.keys.size();
  KeyedIndices pairs{DeviceBuffer<uint64_t>(ctx, n, "test keys"), DeviceBuffer<uint32_t>(ctx, n, "test indices")};
  ctx->synchronize();
  CANYON_CUDA_CHECK(cudaMemcpy(pairs.keys.data(), in.keys.data(), n * sizeof(uint64_t), cudaMemcpyHostToDevice));
  CANYON_CUDA_CHECK(cudaMemcpy(pairs.indices.data(), in.indices.data(), n * sizeof(uint32_t), cudaMemcpyHostToDevice));
  pairs = sort_by_key(ctx, std::move(pairs), n, end_bit);
  ctx->synchronize();
  Pairs out{std::vector<uint64_t>(n), std::vector<uint32_t>(n)};
  CANYON_CUDA_CHECK(cudaMemcpy(out.keys.data(), pairs.keys.data(), n * sizeof(uint64_t), cudaMemcpyDeviceToHost));
  CANYON_CUDA_CHECK(cudaMemcpy(out.indices.data(), pairs.indices.data(), n * sizeof(uint32_t), cudaMemcpyDeviceToHost));
  return out;
}

TEST(CudaVoxelSort, MatchesAStableHostSortAtEverySize) {
  CANYON_REQUIRE_GPU();
  auto ctx = std::make_shared<DeviceContext>(0, 0);
  for (int end_bit : {19, 25, 32}) {
    for (std::size_t n : {2, 3, 511, 4095, 4096, 4097, 8191, 8192, 8193, 70000}) {
      const Pairs in = random_pairs(n, end_bit, unsigned(n) * 31 + unsigned(end_bit));
      const Pairs want = host_sorted(in, end_bit), got = device_sorted(ctx, in, end_bit);
      EXPECT_EQ(got.keys, want.keys) << n << " pairs, end_bit " << end_bit;
      EXPECT_EQ(got.indices, want.indices) << n << " pairs, end_bit " << end_bit;
    }
  }
}

TEST(CudaVoxelSort, UnpackedKeysSortOnAllBits) {
  CANYON_REQUIRE_GPU();
  auto ctx = std::make_shared<DeviceContext>(0, 0);
  Pairs in = random_pairs(5000, 32, 7);
  for (uint64_t& k : in.keys) {
    if (k != kInvalidVoxelKey) k = voxel_key(VoxelCoord{int32_t(k % 97) - 48, int32_t(k % 13) - 6, int32_t(k % 5)});
  }
  const Pairs want = host_sorted(in, 64), got = device_sorted(ctx, in, 64);
  EXPECT_EQ(got.keys, want.keys);
  EXPECT_EQ(got.indices, want.indices);
}

}  // namespace
}  // namespace canyon::cuda
