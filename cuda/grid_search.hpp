#pragma once
// Exact neighbour search in a uniform grid. Cells are visited in shells of growing Chebyshev radius around
// the query's cell; the search stops once no point outside the visited block can beat the k-th best found
// (or come within the distance cap). Candidates are ranked by core/math/distance.hpp exactly as the CPU's
// k-d tree ranks them, so both backends return the same neighbours in the same order.
//
// Why stopping is safe: a point whose cell index along an axis is at least h satisfies x * inv >= h - 2u|h|
// (u = 2^-24, the rounding of the float product inside voxel_coord), so its true distance from the query is
// at least the gap from the query to that face of the block. Float squared distances are within 5u of the
// truth, so a margin of 1e-6 on the squared bound covers them.
#include <math.h>
#include <stdint.h>

#include "core/math/distance.hpp"
#include "core/math/voxel_key.hpp"
#include "cuda/cell_table.hpp"

namespace canyon::cuda {

constexpr int kMaxNeighbors = 32;

// A point of the grid, grouped by cell, with its index in the cloud.
struct alignas(16) GridPoint {
  float x, y, z;
  uint32_t index;
};

// The cell size, and the range of cells that hold points (every cell outside [lo, hi] is empty).
struct GridParams {
  float inv_cell;
  VoxelCoord lo, hi;
};

struct GridView {
  GridParams params;
  CellTableView cells;
  const GridPoint* points;
};

// The k best candidates so far, best first, ranked by neighbor_before.
struct NeighborList {
  int k;
  int count;
  float dist[kMaxNeighbors];
  uint32_t index[kMaxNeighbors];

  CANYON_HD void reset(int k_) {
    k = k_;
    count = 0;
  }
  CANYON_HD bool full() const { return count == k; }
  CANYON_HD float worst() const { return dist[count - 1]; }
  CANYON_HD void offer(float d, uint32_t i) {
    int pos;
    if (count == k) {
      if (!neighbor_before(d, i, dist[k - 1], index[k - 1])) return;
      pos = k - 1;
    } else {
      pos = count++;
    }
    while (pos > 0 && neighbor_before(d, i, dist[pos - 1], index[pos - 1])) {
      dist[pos] = dist[pos - 1];
      index[pos] = index[pos - 1];
      --pos;
    }
    dist[pos] = d;
    index[pos] = i;
  }
};

// NeighborList's interface for k = 1, in registers: a list's runtime k indexes its arrays, which puts them in
// local memory, and the nearest-neighbour searches of every Gauss-Newton iteration pay for that.
struct NearestNeighbor {
  int count = 0;
  float dist = 0.0f;
  uint32_t index = 0;

  CANYON_HD bool full() const { return count == 1; }
  CANYON_HD float worst() const { return dist; }
  CANYON_HD void offer(float d, uint32_t i) {
    if (count == 1 && !neighbor_before(d, i, dist, index)) return;
    count = 1;
    dist = d;
    index = i;
  }
};

// A lower bound on the distance from q to any point whose cell is outside the block of cells within
// Chebyshev radius r of cell c.
CANYON_HD double distance_outside_block(Vec3f q, VoxelCoord c, int r, float inv_cell) {
  const double u2 = 2.0 * 5.9604644775390625e-08;
  const double inv = inv_cell;
  const float qa[3] = {q.x, q.y, q.z};
  const int ca[3] = {c.x, c.y, c.z};
  double bound = INFINITY;
#pragma unroll
  for (int a = 0; a < 3; ++a) {
    const double upper_face = double(ca[a]) + r + 1;  // first cell index beyond the block
    const double lower_face = double(ca[a]) - r;      // the block's lowest cell index
    const double up = (upper_face - u2 * fabs(upper_face)) / inv - qa[a];
    const double down = qa[a] - (lower_face + u2 * fabs(lower_face)) / inv;
    bound = fmin(bound, fmin(up, down));
  }
  return bound - 1e-30;
}

CANYON_HD bool block_covers(VoxelCoord c, int r, VoxelCoord lo, VoxelCoord hi) {
  return c.x - r <= lo.x && c.x + r >= hi.x && c.y - r <= lo.y && c.y + r >= hi.y && c.z - r <= lo.z &&
         c.z + r >= hi.z;
}

template <typename List>
CANYON_HD void visit_cell(const GridView& g, Vec3f q, VoxelCoord cell, float max_sq, List& best) {
  CellRun run;
  if (!find_run(g.cells, voxel_key(cell), run)) return;
  for (uint32_t j = run.start; j < run.start + run.count; ++j) {
    const GridPoint p = g.points[j];
    const float d = squared_distance(q, Vec3f{p.x, p.y, p.z});
    if (d <= max_sq) best.offer(d, p.index);
  }
}

// The cells at Chebyshev distance exactly r from c, clipped to the occupied range.
template <typename List>
CANYON_HD void visit_shell(const GridView& g, Vec3f q, VoxelCoord c, int r, float max_sq, List& best) {
  const VoxelCoord lo = g.params.lo, hi = g.params.hi;
  const int x0 = c.x - r > lo.x ? c.x - r : lo.x, x1 = c.x + r < hi.x ? c.x + r : hi.x;
  const int y0 = c.y - r > lo.y ? c.y - r : lo.y, y1 = c.y + r < hi.y ? c.y + r : hi.y;
  const int z0 = c.z - r > lo.z ? c.z - r : lo.z, z1 = c.z + r < hi.z ? c.z + r : hi.z;
  for (int x = x0; x <= x1; ++x) {
    for (int y = y0; y <= y1; ++y) {
      if (x == c.x - r || x == c.x + r || y == c.y - r || y == c.y + r) {
        for (int z = z0; z <= z1; ++z) visit_cell(g, q, VoxelCoord{x, y, z}, max_sq, best);
      } else {
        if (c.z - r >= z0 && c.z - r <= z1) visit_cell(g, q, VoxelCoord{x, y, c.z - r}, max_sq, best);
        if (c.z + r >= z0 && c.z + r <= z1) visit_cell(g, q, VoxelCoord{x, y, c.z + r}, max_sq, best);
      }
    }
  }
}

// Fills `best` (a NeighborList reset by the caller, or a NearestNeighbor) with the k best points within
// squared distance max_sq (INFINITY: no cap). Returns true when the result is exact, false when shells up
// to max_shell did not settle it. Grids are built so that their points lie within 2^19 cells of the
// origin; a query beyond the key range (2^20 cells) is further than 2^19 cells from all of them and finds
// nothing.
template <typename List>
CANYON_HD bool search_grid(const GridView& g, Vec3f q, float max_sq, int max_shell, List& best) {
  const float inv = g.params.inv_cell;
  const float limit = 1048000.0f;
  if (!(fabsf(q.x * inv) < limit && fabsf(q.y * inv) < limit && fabsf(q.z * inv) < limit)) return true;
  const VoxelCoord c = voxel_coord(q, inv);
  for (int r = 0; r <= max_shell; ++r) {
    visit_shell(g, q, c, r, max_sq, best);
    if (block_covers(c, r, g.params.lo, g.params.hi)) return true;
    const double bound = distance_outside_block(q, c, r, inv);
    if (bound > 0.0) {
      const double bound_sq = bound * bound * (1.0 - 1e-6);
      if (best.full() && double(best.worst()) < bound_sq) return true;
      if (bound_sq > double(max_sq)) return true;
    }
  }
  return false;
}

}  // namespace canyon::cuda
