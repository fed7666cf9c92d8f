#pragma once
// Squared Euclidean distance rounded identically on host and device: the device path forbids fused
// multiply-adds so that both backends see bit-equal distances and so pick the same nearest neighbours.
#include "core/math/vec.hpp"

namespace canyon {

CANYON_HD float squared_distance(Vec3f a, Vec3f b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
#if defined(__CUDA_ARCH__)
  return __fadd_rn(__fadd_rn(__fmul_rn(dx, dx), __fmul_rn(dy, dy)), __fmul_rn(dz, dz));
#else
  return (dx * dx + dy * dy) + dz * dz;
#endif
}

// The neighbour order both backends use: by distance, then by index.
CANYON_HD bool neighbor_before(float dist_a, unsigned index_a, float dist_b, unsigned index_b) {
  return dist_a < dist_b || (dist_a == dist_b && index_a < index_b);
}

}  // namespace canyon
