#pragma once
// H, b and the error of every correspondence of a source cloud at a pose, on the device; only the 6x6
// system comes back (through mapped memory).
#include <cstddef>
#include <memory>

#include "core/backend/backend.hpp"
#include "cuda/neighbor_grid.hpp"
#include "cuda/voxel_map.hpp"

namespace canyon::cuda {

struct SourceView {
  const Vec3f* points;
  const Sym3f* covariances;  // null for point-to-point
  std::size_t size;
};

// G-ICP (or point-to-point) against the nearest target point within params.max_distance.
LinearSystem6 linearize_nearest(const std::shared_ptr<DeviceContext>& ctx, const NeighborGrid& grid,
                                const Vec3f* target_points, const Sym3f* target_covariances, const SourceView& source,
                                const Rigidf& T, const CorrespondenceParams& params);

// VGICP (G-ICP factor) or NDT against the voxels voxel_search(params) visits around each moved source point.
LinearSystem6 linearize_voxels(const std::shared_ptr<DeviceContext>& ctx, const VoxelMapBuffers& map,
                               const SourceView& source, const Rigidf& T, const CorrespondenceParams& params);

}  // namespace canyon::cuda
