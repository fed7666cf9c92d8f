#include "cuda/knn.hpp"

#include "cuda/check.hpp"
#include "cuda/launch.hpp"

namespace canyon::cuda {
namespace {

// The 27 cells around a point settle most queries of a LiDAR cloud; the rest (isolated points, sparse
// far rings) would need many shells, so they go to the brute-force pass instead, which bounds the time
// of the slowest query.
constexpr int kGridShells = 1;
constexpr int kFallbackBlocks = 128;

__global__ void knn_in_grid(GridArgs grid, const Vec3f* points, uint32_t n, int k, uint32_t* out,
                            uint32_t* fallback, uint32_t* fallback_count) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const GridView view = grid_view(grid);
  NeighborList best;
  best.reset(k);
  if (search_grid(view, points[i], INFINITY, kGridShells, best) && best.full()) {
    for (int j = 0; j < k; ++j) out[std::size_t(i) * k + j] = best.index[j];
  } else {
    fallback[atomicAdd(fallback_count, 1u)] = i;
  }
}

// A warp per unsettled query: each lane keeps the k best of every 32nd point, then k rounds of a warp-wide
// minimum by (distance, index) merge the lanes' lists. The order of the fallback list does not matter:
// each query's answer is exact.
__global__ void knn_brute_force(const Vec3f* points, uint32_t n, int k, const uint32_t* fallback,
                                const uint32_t* fallback_count, uint32_t* out) {
  const unsigned lane = threadIdx.x & 31;
  const uint32_t warps = (gridDim.x * blockDim.x) >> 5;
  const uint32_t queries = *fallback_count;
  for (uint32_t w = (blockIdx.x * blockDim.x + threadIdx.x) >> 5; w < queries; w += warps) {
    const uint32_t qi = fallback[w];
    const Vec3f q = points[qi];
    NeighborList best;
    best.reset(k);
    for (uint32_t j = lane; j < n; j += 32) best.offer(squared_distance(q, points[j]), j);
    int head = 0;
    for (int r = 0; r < k; ++r) {
      float d = head < best.count ? best.dist[head] : INFINITY;
      uint32_t idx = head < best.count ? best.index[head] : 0xffffffffu;
      for (int off = 16; off > 0; off >>= 1) {
        const float od = __shfl_xor_sync(0xffffffffu, d, off);
        const uint32_t oi = __shfl_xor_sync(0xffffffffu, idx, off);
        if (neighbor_before(od, oi, d, idx)) d = od, idx = oi;
      }
      if (head < best.count && best.index[head] == idx) ++head;
      if (lane == 0) out[std::size_t(qi) * k + r] = idx;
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
  knn_in_grid<<<blocks_for(n), kThreads, 0, stream>>>(grid_args(grid), points, uint32_t(n), k, out.data(),
                                                      fallback.data(), fallback_count.data());
  CANYON_CUDA_CHECK_LAUNCH("knn_in_grid");
  knn_brute_force<<<kFallbackBlocks, kThreads, 0, stream>>>(points, uint32_t(n), k, fallback.data(),
                                                            fallback_count.data(), out.data());
  CANYON_CUDA_CHECK_LAUNCH("knn_brute_force");
  return out;
}

}  // namespace canyon::cuda
