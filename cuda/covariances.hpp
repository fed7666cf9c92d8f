#pragma once
#include <cstddef>
#include <memory>

#include "core/math/covariance.hpp"
#include "cuda/device_context.hpp"

namespace canyon::cuda {

// covariance_from_neighbors over each point's k neighbour indices (nearest first, as cuda/knn.hpp lists
// them), so the double sums run in the order the CPU backend runs them.
void covariances_from_knn(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, std::size_t n, int k,
                          const uint32_t* neighbors, CovarianceRegularization mode, Sym3f* out);

}  // namespace canyon::cuda
