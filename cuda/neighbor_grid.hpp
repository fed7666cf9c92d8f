#pragma once
// The device's stand-in for a k-d tree: the cloud's points grouped by cell of a uniform grid, a table from
// cell key to the cell's run of points, and the occupied cell range. cuda/grid_search.hpp searches it.
#include <cstddef>
#include <memory>

#include "core/math/vec.hpp"
#include "cuda/device_buffer.hpp"
#include "cuda/grid_search.hpp"

namespace canyon::cuda {

struct NeighborGrid {
  DeviceBuffer<GridParams> params;  // one element, written on the device
  DeviceBuffer<CellSlot> slots;
  uint32_t mask = 0;
  DeviceBuffer<GridPoint> points;
};

// What a kernel needs to rebuild a GridView (the parameters live in device memory).
struct GridArgs {
  const GridParams* params;
  CellTableView cells;
  const GridPoint* points;
};

#if defined(__CUDACC__)
__device__ inline GridView grid_view(const GridArgs& a) { return GridView{*a.params, a.cells, a.points}; }
#endif

inline GridArgs grid_args(const NeighborGrid& g) {
  return GridArgs{g.params.data(), CellTableView{g.slots.data(), g.mask}, g.points.data()};
}

// Cells of edge `cell` when cell > 0; otherwise an edge derived on the device from the cloud's extent and
// point count (about eight points a cell were they spread through the bounding box). `radius` bounds |p|
// of every point (INFINITY: unknown).
NeighborGrid build_neighbor_grid(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, std::size_t n,
                                 float cell, float radius);

// The cell edge used for a cloud downsampled with `leaf` (0: unknown): four leaves keep the 10 nearest
// neighbours of most points of a 0.25 m LiDAR cloud within the 27 cells around them.
inline float neighbor_cell_for_leaf(float leaf) { return leaf > 0.0f ? 4.0f * leaf : 0.0f; }

}  // namespace canyon::cuda
