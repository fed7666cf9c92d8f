#include "cuda/knn.hpp"

#include "cuda/check.hpp"
#include "cuda/launch.hpp"
#include "cuda/warp_grid_search.cuh"

namespace canyon::cuda {
namespace {

constexpr int kWarpsPerBlock = kThreads / 32;
// Six shells of cells four leaves wide settle all but the most isolated points of a LiDAR cloud (a k-th
// neighbour beyond ~6 m); those go to the brute-force pass, which bounds the time of the slowest query.
constexpr int kGridShells = 6;
constexpr int kBruteForceBlocks = 128;
constexpr int kBruteForceUnroll = 4;

__global__ void knn_in_grid(GridArgs grid, const Vec3f* points, uint32_t n, int k, uint32_t* out,
                            uint32_t* fallback, uint32_t* fallback_count) {
  const uint32_t query = (blockIdx.x * blockDim.x + threadIdx.x) >> 5;
  if (query >= n) return;  // the same for the whole warp
  const unsigned lane = threadIdx.x & 31;
  WarpList best;
  if (warp_search_grid(grid_view(grid), points[query], k, INFINITY, kGridShells, best) && best.count == k) {
    if (lane < unsigned(k)) out[std::size_t(query) * k + lane] = best.index;
  } else if (lane == 0) {
    fallback[atomicAdd(fallback_count, 1u)] = query;
  }
}

// A block per unsettled query: each thread keeps the k best of every blockDim-th point, then k rounds of a
// block-wide minimum by (distance, index) merge the threads' lists. The order of the fallback list does not
// matter: each answer is exact.
__global__ void __launch_bounds__(kThreads) knn_brute_force(const Vec3f* points, uint32_t n, int k,
                                                            const uint32_t* fallback, const uint32_t* fallback_count,
                                                            uint32_t* out) {
  __shared__ float warp_dist[kWarpsPerBlock];
  __shared__ uint32_t warp_index[kWarpsPerBlock];
  const unsigned lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
  const uint32_t queries = *fallback_count;
  for (uint32_t f = blockIdx.x; f < queries; f += gridDim.x) {
    const uint32_t qi = fallback[f];
    const Vec3f q = points[qi];
    NeighborList mine;
    mine.reset(k);
    // Several independent loads in flight per thread: the loop is latency-bound otherwise.
    for (uint32_t base = threadIdx.x; base < n; base += kBruteForceUnroll * blockDim.x) {
      Vec3f p[kBruteForceUnroll];
#pragma unroll
      for (int u = 0; u < kBruteForceUnroll; ++u) {
        const uint32_t j = base + u * blockDim.x;
        if (j < n) p[u] = points[j];
      }
#pragma unroll
      for (int u = 0; u < kBruteForceUnroll; ++u) {
        const uint32_t j = base + u * blockDim.x;
        if (j < n) mine.offer(squared_distance(q, p[u]), j);
      }
    }
    int head = 0;
    for (int r = 0; r < k; ++r) {
      float d = head < mine.count ? mine.dist[head] : INFINITY;
      uint32_t i = head < mine.count ? mine.index[head] : kNoIndex;
      warp_min(d, i);
      if (lane == 0) warp_dist[warp] = d, warp_index[warp] = i;
      __syncthreads();
      d = warp_dist[0];
      i = warp_index[0];
      for (int w = 1; w < kWarpsPerBlock; ++w) {
        if (neighbor_before(warp_dist[w], warp_index[w], d, i)) d = warp_dist[w], i = warp_index[w];
      }
      if (head < mine.count && mine.index[head] == i) ++head;
      if (threadIdx.x == 0) out[std::size_t(qi) * k + r] = i;
      __syncthreads();
    }
  }
}

}  // namespace

DeviceBuffer<uint32_t> knn_indices(const std::shared_ptr<DeviceContext>& ctx, const NeighborGrid& grid,
                                   const Vec3f* points, std::size_t n, int k) {
  const cudaStream_t stream = ctx->stream();
  DeviceBuffer<uint32_t> out(ctx, n * std::size_t(k), "the neighbour lists");
  DeviceBuffer<uint32_t> fallback(ctx, n, "the brute-force query list");
  DeviceBuffer<uint32_t> fallback_count(ctx, 1, "the brute-force query count");
  CANYON_CUDA_CHECK(cudaMemsetAsync(fallback_count.data(), 0, sizeof(uint32_t), stream));
  const unsigned blocks = unsigned((n + kWarpsPerBlock - 1) / kWarpsPerBlock);
  knn_in_grid<<<blocks, kThreads, 0, stream>>>(grid_args(grid), points, uint32_t(n), k, out.data(), fallback.data(),
                                               fallback_count.data());
  CANYON_CUDA_CHECK_LAUNCH("knn_in_grid");
  knn_brute_force<<<kBruteForceBlocks, kThreads, 0, stream>>>(points, uint32_t(n), k, fallback.data(),
                                                              fallback_count.data(), out.data());
  CANYON_CUDA_CHECK_LAUNCH("knn_brute_force");
  return out;
}

}  // namespace canyon::cuda
