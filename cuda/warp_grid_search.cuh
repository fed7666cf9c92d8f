#pragma once
// The grid search of cuda/grid_search.hpp with a warp per query. The warp holds one list of the k best,
// lane j holding the j-th, so nothing lives in local memory. For each shell the lanes look up its cells
// (32 at a time), lay the cells' points out end to end, and take 32 points a round; a point that beats
// the k-th best is inserted with a ballot (its rank) and a shift. The shells, the stopping rule and the
// ranking are search_grid's, so the lists are the CPU k-d tree's.
#include "cuda/grid_search.hpp"

namespace canyon::cuda {

constexpr uint32_t kNoIndex = 0xffffffffu;
constexpr unsigned kFullWarp = 0xffffffffu;

// The warp's k best so far: this lane's entry (lane < count) and, in every lane, the count and the k-th
// best (INFINITY and kNoIndex while the list holds fewer than k, so that every point beats it).
struct WarpList {
  float dist;
  uint32_t index;
  int count;
  float kth_dist;
  uint32_t kth_index;
};

__device__ inline WarpList empty_warp_list() { return WarpList{INFINITY, kNoIndex, 0, INFINITY, kNoIndex}; }

// The least (distance, index) of the warp, in every lane.
__device__ inline void warp_min(float& d, uint32_t& i) {
#pragma unroll
  for (int off = 16; off > 0; off >>= 1) {
    const float od = __shfl_xor_sync(kFullWarp, d, off);
    const uint32_t oi = __shfl_xor_sync(kFullWarp, i, off);
    if (neighbor_before(od, oi, d, i)) d = od, i = oi;
  }
}

// Called by all lanes with the same candidate. Its rank is the number of entries before it; the entries
// from that rank on move up one lane and the last falls off.
__device__ inline void warp_list_insert(WarpList& w, int k, float d, uint32_t i) {
  const int lane = int(threadIdx.x & 31);
  const bool ahead = lane < w.count && neighbor_before(w.dist, w.index, d, i);
  const int rank = __popc(__ballot_sync(kFullWarp, ahead));
  if (rank >= k) return;
  const float up_dist = __shfl_up_sync(kFullWarp, w.dist, 1);
  const uint32_t up_index = __shfl_up_sync(kFullWarp, w.index, 1);
  if (lane == rank) {
    w.dist = d;
    w.index = i;
  } else if (lane > rank) {
    w.dist = up_dist;
    w.index = up_index;
  }
  if (w.count < k) ++w.count;
  if (w.count == k) {
    w.kth_dist = __shfl_sync(kFullWarp, w.dist, k - 1);
    w.kth_index = __shfl_sync(kFullWarp, w.index, k - 1);
  }
}

// This lane's cell of the shell at Chebyshev distance exactly r from c (cell number t of the shell's cube),
// as a run of grid points; empty when t is an inner cell, outside the occupied range, or not in the table.
__device__ inline CellRun shell_cell_run(const GridView& g, VoxelCoord c, int r, int t) {
  const int side = 2 * r + 1;
  CellRun run{0, 0};
  if (t >= side * side * side) return run;
  const int dx = t / (side * side) - r, dy = (t / side) % side - r, dz = t % side - r;
  if (max(abs(dx), max(abs(dy), abs(dz))) != r) return run;  // an inner shell, visited already
  const VoxelCoord cell{c.x + dx, c.y + dy, c.z + dz};
  const VoxelCoord lo = g.params.lo, hi = g.params.hi;
  if (cell.x < lo.x || cell.x > hi.x || cell.y < lo.y || cell.y > hi.y || cell.z < lo.z || cell.z > hi.z) return run;
  if (!find_run(g.cells, voxel_key(cell), run)) run.count = 0;
  return run;
}

// Offers every point of the shell within squared distance max_sq to the warp's list.
__device__ inline void warp_visit_shell(const GridView& g, Vec3f q, VoxelCoord c, int r, float max_sq, int k,
                                        WarpList& w) {
  const int lane = int(threadIdx.x & 31);
  const int side = 2 * r + 1;
  for (int t0 = 0; t0 < side * side * side; t0 += 32) {
    const CellRun run = shell_cell_run(g, c, r, t0 + lane);
    uint32_t end = run.count;  // where this lane's cell ends in the shell's points laid end to end
#pragma unroll
    for (int off = 1; off < 32; off <<= 1) {
      const uint32_t below = __shfl_up_sync(kFullWarp, end, off);
      if (lane >= off) end += below;
    }
    const uint32_t begin = end - run.count;
    const uint32_t total = __shfl_sync(kFullWarp, end, 31);
    for (uint32_t base = 0; base < total; base += 32) {
      const uint32_t slot = base + uint32_t(lane);
      int owner = 0;  // the lane whose cell holds `slot`: the number of lanes whose cells end at or before it
#pragma unroll
      for (int step = 16; step > 0; step >>= 1) {
        if (__shfl_sync(kFullWarp, end, owner + step - 1) <= slot) owner += step;
      }
      const uint32_t start = __shfl_sync(kFullWarp, run.start, owner);
      const uint32_t first = __shfl_sync(kFullWarp, begin, owner);
      float d = INFINITY;
      uint32_t index = kNoIndex;
      bool admitted = false;
      if (slot < total) {
        const GridPoint p = g.points[start + (slot - first)];
        d = squared_distance(q, Vec3f{p.x, p.y, p.z});
        index = p.index;
        admitted = d <= max_sq && neighbor_before(d, index, w.kth_dist, w.kth_index);
      }
      unsigned pending = __ballot_sync(kFullWarp, admitted);
      while (pending) {
        const int from = __ffs(pending) - 1;
        warp_list_insert(w, k, __shfl_sync(kFullWarp, d, from), __shfl_sync(kFullWarp, index, from));
        // Candidates of this round that the insert pushed out of the list need no insert of their own.
        pending &= __ballot_sync(kFullWarp, neighbor_before(d, index, w.kth_dist, w.kth_index)) & ~(1u << from);
      }
    }
  }
}

// Called by all 32 lanes with the same query. Leaves in `w` the k best points within squared distance
// max_sq and returns true when that is exact; false when shells up to max_shell did not settle it. The
// stopping rule and the out-of-range rule are those of search_grid.
__device__ inline bool warp_search_grid(const GridView& g, Vec3f q, int k, float max_sq, int max_shell, WarpList& w) {
  w = empty_warp_list();
  const float inv = g.params.inv_cell;
  const float limit = 1048000.0f;
  if (!(fabsf(q.x * inv) < limit && fabsf(q.y * inv) < limit && fabsf(q.z * inv) < limit)) return true;
  const VoxelCoord c = voxel_coord(q, inv);
  for (int r = 0; r <= max_shell; ++r) {
    warp_visit_shell(g, q, c, r, max_sq, k, w);
    if (block_covers(c, r, g.params.lo, g.params.hi)) return true;
    const double bound = distance_outside_block(q, c, r, inv);
    if (bound > 0.0) {
      const double bound_sq = bound * bound * (1.0 - 1e-6);
      if (w.count == k && double(w.kth_dist) < bound_sq) return true;
      if (bound_sq > double(max_sq)) return true;
    }
  }
  return false;
}

}  // namespace canyon::cuda
