#pragma once
#include <cstddef>
#include <memory>

#include "core/backend/backend.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

struct DownsampledPoints {
  DeviceBuffer<Vec3f> points;  // room for the input's count; the first `count` are valid
  DeviceBuffer<float> times;   // the voxels' mean point times, when the input has times
  std::size_t count = 0;
};

// Range filter, then the centroid of each occupied voxel in voxel-key order, summed in double in point
// order as cpu/downsample.cpp sums it (see Backend::downsample), and likewise the mean of the points' times
// when `times` is not null. Waits for the device to learn the count.
DownsampledPoints downsample(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, const float* times,
                             std::size_t n, const DownsampleParams& params);

}  // namespace canyon::cuda
