#pragma once
// The grid search of cuda/grid_search.hpp with a warp per query: the lanes take the cells of each shell in
// turn, each keeps the k best of the cells it visited, and after every shell a warp-wide merge gives the
// k best so far for the same stopping rule. A query's cells and candidates are spread over 32 lanes
// instead of walked by one thread, which is what bounds the time of a kernel whose slowest query decides.
#include "cuda/grid_search.hpp"

namespace canyon::cuda {

// The warp's merged k best: lane j (j < count) holds the j-th best.
struct WarpBest {
  float dist;
  uint32_t index;
  int count;  // merged entries, at most k
  float kth;  // the k-th best distance; INFINITY while the warp holds fewer than k
};

constexpr uint32_t kNoIndex = 0xffffffffu;

// The least (distance, index) of the warp, in every lane.
__device__ inline void warp_min(float& d, uint32_t& i) {
#pragma unroll
  for (int off = 16; off > 0; off >>= 1) {
    const float od = __shfl_xor_sync(0xffffffffu, d, off);
    const uint32_t oi = __shfl_xor_sync(0xffffffffu, i, off);
    if (neighbor_before(od, oi, d, i)) d = od, i = oi;
  }
}

// k rounds of warp_min over the heads of the lanes' lists (each index is in one lane's list only).
__device__ inline WarpBest warp_merge(const NeighborList& mine, int k) {
  const int lane = int(threadIdx.x & 31);
  WarpBest out{INFINITY, kNoIndex, 0, INFINITY};
  int head = 0;
  for (int r = 0; r < k; ++r) {
    float d = head < mine.count ? mine.dist[head] : INFINITY;
    uint32_t i = head < mine.count ? mine.index[head] : kNoIndex;
    warp_min(d, i);
    if (i == kNoIndex) break;  // the warp holds fewer than k: every lane sees it
    if (head < mine.count && mine.index[head] == i) ++head;
    if (lane == r) out.dist = d, out.index = i;
    out.count = r + 1;
    if (r == k - 1) out.kth = d;
  }
  return out;
}

// The cells at Chebyshev distance exactly r from c, clipped to the occupied range, dealt to the lanes.
__device__ inline void warp_visit_shell(const GridView& g, Vec3f q, VoxelCoord c, int r, float max_sq,
                                        NeighborList& mine) {
  const VoxelCoord lo = g.params.lo, hi = g.params.hi;
  const int side = 2 * r + 1;
  const int cells = side * side * side;
  for (int t = int(threadIdx.x & 31); t < cells; t += 32) {
    const int dx = t / (side * side) - r, dy = (t / side) % side - r, dz = t % side - r;
    if (max(abs(dx), max(abs(dy), abs(dz))) != r) continue;  // an inner shell, visited already
    const VoxelCoord cell{c.x + dx, c.y + dy, c.z + dz};
    if (cell.x < lo.x || cell.x > hi.x || cell.y < lo.y || cell.y > hi.y || cell.z < lo.z || cell.z > hi.z) continue;
    visit_cell(g, q, cell, max_sq, mine);
  }
}

// Called by all 32 lanes with the same query. Fills `best` with the k best points within squared distance
// max_sq and returns true when that is exact; false when shells up to max_shell did not settle it. The
// stopping rule and the out-of-range rule are those of search_grid.
__device__ inline bool warp_search_grid(const GridView& g, Vec3f q, int k, float max_sq, int max_shell,
                                        NeighborList& mine, WarpBest& best) {
  mine.reset(k);
  best = WarpBest{INFINITY, kNoIndex, 0, INFINITY};
  const float inv = g.params.inv_cell;
  const float limit = 1048000.0f;
  if (!(fabsf(q.x * inv) < limit && fabsf(q.y * inv) < limit && fabsf(q.z * inv) < limit)) return true;
  const VoxelCoord c = voxel_coord(q, inv);
  for (int r = 0; r <= max_shell; ++r) {
    warp_visit_shell(g, q, c, r, max_sq, mine);
    best = warp_merge(mine, k);
    if (block_covers(c, r, g.params.lo, g.params.hi)) return true;
    const double bound = distance_outside_block(q, c, r, inv);
    if (bound > 0.0) {
      const double bound_sq = bound * bound * (1.0 - 1e-6);
      if (best.count == k && double(best.kth) < bound_sq) return true;
      if (bound_sq > double(max_sq)) return true;
    }
  }
  return false;
}

}  // namespace canyon::cuda
