#pragma once
#include <cstddef>
#include <memory>

#include "core/backend/backend.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

struct DownsampledPoints {
  DeviceBuffer<Vec3f> points;  // room for the input's count; the first `count` are valid
  std::size_t count = 0;
};

// Range filter, then the centroid of each occupied voxel in voxel-key order, summed in double in point
// order as cpu/downsample.cpp sums it (see Backend::downsample). Waits for the device to learn the count.
DownsampledPoints downsample(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, std::size_t n,
                             const DownsampleParams& params);

}  // namespace canyon::cuda
