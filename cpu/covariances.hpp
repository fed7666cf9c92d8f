#pragma once
#include "core/backend/backend.hpp"
#include "core/search/kdtree.hpp"

namespace canyon::cpu {

// Covariances from the exact k nearest neighbours (the point itself included), found in `tree` (built over
// cloud.points); fewer than k points in the cloud is an InputError.
void estimate_covariances(PointCloud& cloud, const KdTree& tree, const CovarianceParams& params, int threads);

}  // namespace canyon::cpu
