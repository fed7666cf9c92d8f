#include "cuda/sort_by_voxel.hpp"

#include <cmath>
#include <cub/block/block_radix_sort.cuh>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_scan.cuh>

#include "cuda/check.hpp"
#include "cuda/launch.hpp"

namespace canyon::cuda {
namespace {

__global__ void mark_runs_kernel(const uint64_t* keys, uint32_t n, uint32_t* flags) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const uint64_t key = keys[i];
  flags[i] = key != kInvalidVoxelKey && (i == 0 || keys[i - 1] != key) ? 1u : 0u;
}

__global__ void run_starts_kernel(const uint64_t* keys, const uint32_t* flags, const uint32_t* run_ids, uint32_t n,
                                  uint32_t* starts) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (flags[i]) starts[run_ids[i]] = i;
  if (keys[i] != kInvalidVoxelKey && (i == n - 1 || keys[i + 1] == kInvalidVoxelKey)) {
    starts[run_ids[i] + flags[i]] = i + 1;
  }
}

// One block sorts up to kBlockSortThreads * Items pairs in shared memory: a single launch and no scratch,
// where the device-wide sort costs a histogram, a scan and a launch a digit, about 40 us for a few thousand
// keys. The keys are packed (end_bit <= 32), so they are sorted as 32-bit words; kInvalidVoxelKey truncates
// to ~0u, which no packed key reaches. Each thread loads a consecutive run (blocked), and the sort is stable,
// so equal keys keep ascending input positions, as the device-wide sort leaves them; the padding behind n
// sorts behind every real pair.
constexpr int kBlockSortThreads = 512;

template <int Items>
using BlockSort = cub::BlockRadixSort<uint32_t, kBlockSortThreads, Items, uint32_t>;

template <int Items>
__global__ void __launch_bounds__(kBlockSortThreads) block_sort_kernel(uint64_t* keys, uint32_t* indices, uint32_t n,
                                                                       int end_bit) {
  __shared__ typename BlockSort<Items>::TempStorage temp;
  uint32_t k[Items], v[Items];
#pragma unroll
  for (int i = 0; i < Items; ++i) {
    const uint32_t j = threadIdx.x * Items + i;
    k[i] = j < n ? uint32_t(keys[j]) : ~0u;
    v[i] = j < n ? indices[j] : 0u;
  }
  BlockSort<Items>(temp).SortBlockedToStriped(k, v, 0, end_bit);
#pragma unroll
  for (int i = 0; i < Items; ++i) {
    const uint32_t j = i * kBlockSortThreads + threadIdx.x;
    if (j < n) {
      keys[j] = k[i] == ~0u ? kInvalidVoxelKey : uint64_t(k[i]);
      indices[j] = v[i];
    }
  }
}

template <int Items>
void block_sort(const std::shared_ptr<DeviceContext>& ctx, KeyedIndices& pairs, std::size_t n, int end_bit) {
  static_assert(sizeof(typename BlockSort<Items>::TempStorage) <= 48 * 1024, "static shared memory only");
  block_sort_kernel<Items><<<1, kBlockSortThreads, 0, ctx->stream()>>>(pairs.keys.data(), pairs.indices.data(),
                                                                       uint32_t(n), end_bit);
  CANYON_CUDA_CHECK_LAUNCH("block_sort_kernel");
}

}  // namespace

SortKeys sort_keys_for(float radius, float inv_cell) {
  SortKeys keys;
  const double cells = double(radius) * double(inv_cell);
  // Two cells of margin absorb the rounding of coordinates and of the product inside voxel_coord.
  if (!(cells < 1e6)) return keys;
  const int32_t reach = int32_t(std::ceil(cells)) + 2;
  int bits = 1;
  while ((int64_t(1) << bits) < 2 * int64_t(reach) + 1) ++bits;
  if (3 * bits + 1 > 32) return keys;
  keys.bits = bits;
  keys.offset = reach;
  return keys;
}

KeyedIndices sort_by_key(const std::shared_ptr<DeviceContext>& ctx, KeyedIndices pairs, std::size_t n, int end_bit) {
  if (n < 2) return pairs;
  // The smaller block when it holds them: a pass costs what the block holds, not n. Sixteen pairs a thread
  // is the most that stays in registers.
  if (end_bit <= 32 && n <= 16 * kBlockSortThreads) {
    if (n <= 8 * kBlockSortThreads) {
      block_sort<8>(ctx, pairs, n, end_bit);
    } else {
      block_sort<16>(ctx, pairs, n, end_bit);
    }
    return pairs;
  }
  DeviceBuffer<uint64_t> keys_alt(ctx, n, "the voxel sort's keys");
  DeviceBuffer<uint32_t> indices_alt(ctx, n, "the voxel sort's indices");
  cub::DoubleBuffer<uint64_t> keys(pairs.keys.data(), keys_alt.data());
  cub::DoubleBuffer<uint32_t> values(pairs.indices.data(), indices_alt.data());
  std::size_t temp_bytes = 0;
  CANYON_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, temp_bytes, keys, values, int(n), 0, end_bit, ctx->stream()));
  DeviceBuffer<unsigned char> temp(ctx, temp_bytes, "the voxel sort's scratch");
  CANYON_CUDA_CHECK(
      cub::DeviceRadixSort::SortPairs(temp.data(), temp_bytes, keys, values, int(n), 0, end_bit, ctx->stream()));
  KeyedIndices out;
  out.keys = keys.Current() == pairs.keys.data() ? std::move(pairs.keys) : std::move(keys_alt);
  out.indices = values.Current() == pairs.indices.data() ? std::move(pairs.indices) : std::move(indices_alt);
  return out;
}

void mark_runs(const std::shared_ptr<DeviceContext>& ctx, const uint64_t* keys, std::size_t n, uint32_t* flags) {
  if (n == 0) return;
  mark_runs_kernel<<<blocks_for(n), kThreads, 0, ctx->stream()>>>(keys, uint32_t(n), flags);
  CANYON_CUDA_CHECK_LAUNCH("mark_runs_kernel");
}

void run_starts(const std::shared_ptr<DeviceContext>& ctx, const uint64_t* keys, const uint32_t* flags,
                const uint32_t* run_ids, std::size_t n, uint32_t* starts) {
  if (n == 0) return;
  run_starts_kernel<<<blocks_for(n), kThreads, 0, ctx->stream()>>>(keys, flags, run_ids, uint32_t(n), starts);
  CANYON_CUDA_CHECK_LAUNCH("run_starts_kernel");
}

void exclusive_sum(const std::shared_ptr<DeviceContext>& ctx, const uint32_t* in, uint32_t* out, std::size_t n) {
  if (n == 0) return;
  std::size_t temp_bytes = 0;
  CANYON_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(nullptr, temp_bytes, in, out, int(n), ctx->stream()));
  DeviceBuffer<unsigned char> temp(ctx, temp_bytes, "the prefix sum's scratch");
  CANYON_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(temp.data(), temp_bytes, in, out, int(n), ctx->stream()));
}

}  // namespace canyon::cuda
