#pragma once
// Deskew on the device: each point moved by core/math/deskew_point.hpp, as the CPU backend moves it.
#include <cstddef>
#include <memory>

#include "core/math/deskew_point.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

// out[i] = deskew_point(table, window, times[i], points[i]) for the n points; table holds kDeskewSteps + 1
// poses in host memory.
DeviceBuffer<Vec3f> deskew_points(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, const float* times,
                                  std::size_t n, const Rigidf* table, const DeskewWindow& window);

}  // namespace canyon::cuda
