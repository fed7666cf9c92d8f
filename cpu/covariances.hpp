#pragma once
#include "core/backend/backend.hpp"

namespace canyon::cpu {

// Covariances from the exact k nearest neighbours (the point itself included); fewer than k points in
// the cloud is an InputError.
void estimate_covariances(PointCloud& cloud, const CovarianceParams& params, int threads);

}  // namespace canyon::cpu
