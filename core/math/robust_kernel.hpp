#pragma once
// Robust kernels as iteratively reweighted least squares: a weight on each residual's H and b, and the
// cost rho that the Levenberg-Marquardt acceptance test compares.
#include <math.h>

#include "core/math/host_device.hpp"

namespace canyon {

struct RobustKernel {
  // delta <= 0 disables the kernel (plain least squares).
  float huber_delta;
};

// e2 is the squared (Mahalanobis) residual norm.
CANYON_HD float robust_weight(const RobustKernel& k, float e2) {
  if (k.huber_delta <= 0.0f) return 1.0f;
  const float e = sqrtf(e2);
  return e <= k.huber_delta ? 1.0f : k.huber_delta / e;
}

CANYON_HD float robust_cost(const RobustKernel& k, float e2) {
  if (k.huber_delta <= 0.0f) return e2;
  const float e = sqrtf(e2);
  return e <= k.huber_delta ? e2 : 2.0f * k.huber_delta * e - k.huber_delta * k.huber_delta;
}

}  // namespace canyon
