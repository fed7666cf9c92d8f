#pragma once
// Deskew on the device: each point moved, and its covariance rotated, by core/math/deskew_point.hpp, as the
// CPU backend moves them.
#include <cstddef>
#include <memory>

#include "core/math/deskew_point.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

// out_points[i] = deskew_point(table, window, times[i], points[i]) for the n points, and likewise
// out_covariances[i] when covariances is not null; table holds kDeskewSteps + 1 poses in host memory.
void deskew_points(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, const Sym3f* covariances,
                   const float* times, std::size_t n, const Rigidf* table, const DeskewWindow& window,
                   Vec3f* out_points, Sym3f* out_covariances);

}  // namespace canyon::cuda
