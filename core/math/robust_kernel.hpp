#pragma once
// Robust kernels as iteratively reweighted least squares: a weight on each residual's H and b, and the
// cost rho that the Levenberg-Marquardt acceptance test compares. With rho a function of the squared
// residual e2, the weight is d rho / d e2, so plain least squares is rho = e2 with weight 1.
#include <math.h>

#include "core/math/host_device.hpp"

namespace canyon {

enum class RobustKernelType : int {
  kNone = 0,          // plain least squares
  kHuber = 1,         // quadratic within `scale`, linear beyond: bounded influence, convex
  kGemanMcClure = 2,  // rho = s^2 e2 / (s^2 + e2): influence falls to zero far beyond `scale`, so points
                      // that moved (traffic) stop pulling; not convex, hence a good prediction first
};

struct RobustKernel {
  RobustKernelType type = RobustKernelType::kNone;
  // In the residual's units: Mahalanobis for G-ICP/VGICP (with plane-regularised covariances, whose normal
  // variances sum to 2e-3 m^2, 1 is a point about 4.5 cm off its plane), metres for point-to-point ICP.
  float scale = 1.0f;
};

CANYON_HD float robust_weight(const RobustKernel& k, float e2) {
  switch (k.type) {
    case RobustKernelType::kHuber: {
      const float e = sqrtf(e2);
      return e <= k.scale ? 1.0f : k.scale / e;
    }
    case RobustKernelType::kGemanMcClure: {
      const float s2 = k.scale * k.scale;
      const float r = s2 / (s2 + e2);
      return r * r;
    }
    default: return 1.0f;
  }
}

CANYON_HD float robust_cost(const RobustKernel& k, float e2) {
  switch (k.type) {
    case RobustKernelType::kHuber: {
      const float e = sqrtf(e2);
      return e <= k.scale ? e2 : 2.0f * k.scale * e - k.scale * k.scale;
    }
    case RobustKernelType::kGemanMcClure: {
      const float s2 = k.scale * k.scale;
      return s2 * e2 / (s2 + e2);
    }
    default: return e2;
  }
}

}  // namespace canyon
