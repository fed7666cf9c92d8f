#include "cuda/neighbor_grid.hpp"

#include <math.h>

#include "cuda/check.hpp"
#include "cuda/launch.hpp"
#include "cuda/sort_by_voxel.hpp"

namespace canyon::cuda {
namespace {

constexpr int kBoundsThreads = 1024;

// One block: min and max corner of the cloud (order-free, so deterministic), then the grid parameters.
__global__ void __launch_bounds__(kBoundsThreads) grid_bounds(const Vec3f* points, uint32_t n, float cell,
                                                              GridParams* out) {
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (uint32_t i = threadIdx.x; i < n; i += blockDim.x) {
    const Vec3f p = points[i];
    lo[0] = fminf(lo[0], p.x), lo[1] = fminf(lo[1], p.y), lo[2] = fminf(lo[2], p.z);
    hi[0] = fmaxf(hi[0], p.x), hi[1] = fmaxf(hi[1], p.y), hi[2] = fmaxf(hi[2], p.z);
  }
#pragma unroll
  for (int a = 0; a < 3; ++a) {
    for (int off = 16; off > 0; off >>= 1) {
      lo[a] = fminf(lo[a], __shfl_xor_sync(0xffffffffu, lo[a], off));
      hi[a] = fmaxf(hi[a], __shfl_xor_sync(0xffffffffu, hi[a], off));
    }
  }
  __shared__ float warp_lo[3][kBoundsThreads / 32], warp_hi[3][kBoundsThreads / 32];
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
  if (lane == 0) {
    for (int a = 0; a < 3; ++a) warp_lo[a][warp] = lo[a], warp_hi[a][warp] = hi[a];
  }
  __syncthreads();
  if (threadIdx.x != 0) return;
  for (int w = 1; w < kBoundsThreads / 32; ++w) {
    for (int a = 0; a < 3; ++a) lo[a] = fminf(lo[a], warp_lo[a][w]), hi[a] = fmaxf(hi[a], warp_hi[a][w]);
  }
  if (!(cell > 0.0f)) {
    const float ex = hi[0] - lo[0], ey = hi[1] - lo[1], ez = hi[2] - lo[2];
    const float extent = fmaxf(ex, fmaxf(ey, ez));
    if (extent > 0.0f) {
      // A flat or linear cloud still gets a sensible cell: thin extents count as a thousandth of the widest.
      const float floor_extent = extent * 1e-3f;
      const float volume = fmaxf(ex, floor_extent) * fmaxf(ey, floor_extent) * fmaxf(ez, floor_extent);
      cell = cbrtf(8.0f * volume / float(n));
    } else {
      cell = 1.0f;
    }
    // Keep every point within 2^19 cells of the origin (grid_search.hpp relies on it).
    float reach = 0.0f;
    for (int a = 0; a < 3; ++a) reach = fmaxf(reach, fmaxf(fabsf(lo[a]), fabsf(hi[a])));
    cell = fmaxf(cell, reach / 524288.0f);
  }
  const float inv = 1.0f / cell;
  out->inv_cell = inv;
  // floor(x * inv) never decreases with x, so the corners' cells bound every point's cell.
  out->lo = voxel_coord(Vec3f{lo[0], lo[1], lo[2]}, inv);
  out->hi = voxel_coord(Vec3f{hi[0], hi[1], hi[2]}, inv);
}

__global__ void grid_keys(const Vec3f* points, uint32_t n, const GridParams* params, SortKeys sort_keys,
                          uint64_t* keys, uint32_t* indices) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keys[i] = sort_keys(voxel_coord(points[i], params->inv_cell));
  indices[i] = i;
}

__global__ void grid_fill(const uint64_t* keys, const uint32_t* indices, uint32_t n, const Vec3f* points,
                          const GridParams* params, GridPoint* out, CellSlot* slots, uint32_t mask) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const uint32_t src = indices[i];
  const Vec3f p = points[src];
  out[i] = GridPoint{p.x, p.y, p.z, src};
  const uint64_t key = keys[i];
  if (i > 0 && keys[i - 1] == key) return;
  uint32_t end = i + 1;
  while (end < n && keys[end] == key) ++end;
  insert_run(slots, mask, voxel_key(p, params->inv_cell), CellRun{i, end - i});
}

}  // namespace

NeighborGrid build_neighbor_grid(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, std::size_t n,
                                 float cell, float radius) {
  NeighborGrid g;
  const cudaStream_t stream = ctx->stream();
  const uint32_t count = uint32_t(n);
  g.params = DeviceBuffer<GridParams>(ctx, 1, "the neighbour grid's parameters");
  grid_bounds<<<1, kBoundsThreads, 0, stream>>>(points, count, cell, g.params.data());
  CANYON_CUDA_CHECK_LAUNCH("grid_bounds");

  const uint32_t slots = cell_table_slots(n);
  g.mask = slots - 1;
  g.slots = DeviceBuffer<CellSlot>(ctx, slots, "the neighbour grid's cell table");
  CANYON_CUDA_CHECK(cudaMemsetAsync(g.slots.data(), 0xff, g.slots.bytes(), stream));
  g.points = DeviceBuffer<GridPoint>(ctx, n, "the neighbour grid's points");
  if (n == 0) return g;

  KeyedIndices pairs{DeviceBuffer<uint64_t>(ctx, n, "the neighbour grid's keys"),
                     DeviceBuffer<uint32_t>(ctx, n, "the neighbour grid's indices")};
  // A cell edge derived on the device is not known here: then the keys are voxel_key itself.
  const SortKeys sort_keys = cell > 0.0f ? sort_keys_for(radius, 1.0f / cell) : SortKeys{};
  grid_keys<<<blocks_for(n), kThreads, 0, stream>>>(points, count, g.params.data(), sort_keys, pairs.keys.data(),
                                                    pairs.indices.data());
  CANYON_CUDA_CHECK_LAUNCH("grid_keys");
  pairs = sort_by_key(ctx, std::move(pairs), n, sort_keys.end_bit());
  grid_fill<<<blocks_for(n), kThreads, 0, stream>>>(pairs.keys.data(), pairs.indices.data(), count, points,
                                                    g.params.data(), g.points.data(), g.slots.data(), g.mask);
  CANYON_CUDA_CHECK_LAUNCH("grid_fill");
  return g;
}

}  // namespace canyon::cuda
