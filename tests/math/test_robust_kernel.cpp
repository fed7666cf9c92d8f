// The robust kernels of core/math/robust_kernel.hpp: each weight is the derivative of its cost in the squared
// residual (what IRLS and the LM acceptance test both rely on), and each kernel bounds what a far point can do.
#include <gtest/gtest.h>

#include "core/math/robust_kernel.hpp"

namespace canyon {
namespace {

const RobustKernel kKernels[] = {{RobustKernelType::kNone, 1.0f},
                                 {RobustKernelType::kHuber, 0.3f},
                                 {RobustKernelType::kGemanMcClure, 0.3f}};

TEST(RobustKernel, WeightIsTheDerivativeOfTheCostInTheSquaredResidual) {
  for (const RobustKernel& k : kKernels) {
    for (double e2 : {1e-3, 0.01, 0.05, 0.09, 0.2, 1.0, 10.0, 400.0}) {
      const double h = 1e-4 * e2;
      const double numeric = (double(robust_cost(k, float(e2 + h))) - robust_cost(k, float(e2 - h))) / (2 * h);
      EXPECT_NEAR(robust_weight(k, float(e2)), numeric, 2e-3 * (1 + numeric))
          << "kernel " << int(k.type) << " at e2 " << e2;
    }
  }
}

TEST(RobustKernel, InsideTheScaleAPointCountsFully) {
  for (const RobustKernel& k : kKernels) {
    EXPECT_FLOAT_EQ(robust_weight(k, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(robust_cost(k, 0.0f), 0.0f);
  }
  EXPECT_FLOAT_EQ(robust_weight(kKernels[1], 0.08f), 1.0f);  // Huber: quadratic up to its scale
  EXPECT_FLOAT_EQ(robust_cost(kKernels[1], 0.08f), 0.08f);
}

TEST(RobustKernel, FarPointsPullLinearlyUnderHuberAndNotAtAllUnderGemanMcClure) {
  const float e = 30.0f;  // a point on a car that moved, a hundred scales away
  // Huber: the weighted residual w * e stays at the scale, so the pull is bounded but constant.
  EXPECT_NEAR(robust_weight(kKernels[1], e * e) * e, 0.3f, 1e-6f);
  // Geman-McClure: the pull w * e falls as scale^4 / e^3 (3e-7 here), and the cost saturates at scale^2.
  EXPECT_NEAR(robust_weight(kKernels[2], e * e) * e, 0.3f * 0.3f * 0.3f * 0.3f / (e * e * e), 1e-9f);
  EXPECT_LT(robust_cost(kKernels[2], e * e), 0.09f);
  EXPECT_GT(robust_cost(kKernels[2], e * e), 0.0899f);
  EXPECT_FLOAT_EQ(robust_weight(kKernels[0], e * e), 1.0f);
}

}  // namespace
}  // namespace canyon
