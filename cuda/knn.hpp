#pragma once
#include <cstddef>
#include <memory>

#include "core/math/vec.hpp"
#include "cuda/device_buffer.hpp"
#include "cuda/neighbor_grid.hpp"

namespace canyon::cuda {

// The exact k nearest neighbours (k <= kMaxNeighbors, n >= k) of every point among the cloud's own points,
// the point itself included: n * k indices, nearest first, ties broken by index. `grid` is the cloud's
// (build_neighbor_grid over the same points).
DeviceBuffer<uint32_t> knn_indices(const std::shared_ptr<DeviceContext>& ctx, const NeighborGrid& grid,
                                   const Vec3f* points, std::size_t n, int k);

}  // namespace canyon::cuda
