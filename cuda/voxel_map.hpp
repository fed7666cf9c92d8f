#pragma once
// The Gaussian voxel map of VGICP on the device: per voxel the mean of its points and the mean of their
// covariances, summed in double in point order (as cpu/voxel_map.cpp sums them), stored in key order, with
// a table from voxel key to voxel for the correspondence search.
#include <cstddef>
#include <memory>

#include "core/math/vec.hpp"
#include "cuda/cell_table.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

struct VoxelMapBuffers {
  float resolution = 1.0f;
  DeviceBuffer<uint64_t> keys;  // room for every input point; the first voxel_count are valid
  DeviceBuffer<Vec3f> means;
  DeviceBuffer<Sym3f> covariances;
  DeviceBuffer<uint32_t> counts;
  DeviceBuffer<CellSlot> slots;  // key -> {voxel, points in it}
  uint32_t mask = 0;
  DeviceBuffer<uint32_t> voxel_count;  // one element, written on the device
};

// `covariances` holds one per point; `radius` bounds |p| of every point (INFINITY: unknown). Nothing waits
// for the device here.
VoxelMapBuffers build_voxel_map(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points,
                                const Sym3f* covariances, std::size_t n, float radius, float resolution);

}  // namespace canyon::cuda
