#pragma once
#include "core/backend/backend.hpp"

namespace canyon::cpu {

// Range filter, then the centroid of each occupied voxel, in voxel-key order (see Backend::downsample).
PointCloud downsample(const PointCloud& cloud, const DownsampleParams& params, int threads);

}  // namespace canyon::cpu
