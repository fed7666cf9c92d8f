#pragma once
// A voxel map of normal distributions on the device, summed in double in point order (as cpu/voxel_map.cpp
// sums them), stored in key order, with a table from voxel key to voxel for the correspondence search.
// VGICP's holds per voxel the mean of the points and the mean of their covariances; NDT's the mean and the
// inverse covariance of core/math/ndt_voxel.hpp, and only the voxels the score uses are in the table.
#include <cstddef>
#include <memory>

#include "core/math/ndt_voxel.hpp"
#include "core/math/vec.hpp"
#include "cuda/cell_table.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

struct VoxelMapBuffers {
  float resolution = 1.0f;
  DeviceBuffer<uint64_t> keys;  // room for every input point; the first voxel_count are valid
  DeviceBuffer<Vec3f> means;
  DeviceBuffer<Sym3f> covariances;  // VGICP: mean covariance; NDT: inverse covariance
  DeviceBuffer<uint32_t> counts;
  DeviceBuffer<CellSlot> slots;  // key -> {voxel, points in it}
  uint32_t mask = 0;
  DeviceBuffer<uint32_t> voxel_count;  // one element, written on the device
};

// VGICP: `covariances` holds one per point. NDT (covariances null): the points' statistics with `ndt`.
// `radius` bounds |p| of every point (INFINITY: unknown). Nothing waits for the device here.
VoxelMapBuffers build_voxel_map(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points,
                                const Sym3f* covariances, std::size_t n, float radius, float resolution,
                                const NdtVoxelParams& ndt = NdtVoxelParams{});

}  // namespace canyon::cuda
