// fast_atan2 against the exact arctangent (double atan2 of the same floats): the error bound its header
// states over random directions at every scale, dense sweeps around the octant boundaries, and atan2's
// special values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/fast_atan2.hpp"

namespace canyon {
namespace {

constexpr double kMaxError = 3.5e-7;  // rad, as the header states

double error(float y, float x) { return std::fabs(double(fast_atan2(y, x)) - std::atan2(double(y), double(x))); }

TEST(FastAtan2, WithinItsBoundEverywhere) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::uniform_int_distribution<int> e(-20, 20);
  double worst = 0, libm = 0;
  for (int i = 0; i < 2000000; ++i) {
    const float s = std::ldexp(1.0f, e(rng));
    const float y = s * u(rng), x = s * u(rng);
    worst = std::max(worst, error(y, x));
    libm = std::max(libm, std::fabs(double(std::atan2(y, x)) - std::atan2(double(y), double(x))));
  }
  EXPECT_LT(worst, kMaxError);
  std::printf("  worst error over 2M random directions: %.3g rad (libm's atan2f: %.3g)\n", worst, libm);
}

TEST(FastAtan2, WithinItsBoundAroundTheOctantBoundaries) {
  // Angles on a 1e-5 rad grid through 0, +-pi/4, +-pi/2, +-3pi/4 and +-pi, where the reduction switches.
  double worst = 0;
  for (int octant = -4; octant <= 4; ++octant)
    for (int k = -2000; k <= 2000; ++k) {
      const double t = octant * M_PI / 4 + k * 1e-5;
      worst = std::max(worst, error(float(std::sin(t) * 30.0), float(std::cos(t) * 30.0)));
    }
  EXPECT_LT(worst, kMaxError);
}

TEST(FastAtan2, SpecialValuesAreAtan2s) {
  const float pi = float(M_PI), half = float(M_PI / 2);
  EXPECT_EQ(fast_atan2(0.0f, 1.0f), 0.0f);
  EXPECT_TRUE(std::signbit(fast_atan2(-0.0f, 1.0f)));
  EXPECT_EQ(fast_atan2(0.0f, 0.0f), 0.0f);
  EXPECT_TRUE(std::signbit(fast_atan2(-0.0f, 0.0f)));
  EXPECT_EQ(fast_atan2(0.0f, -0.0f), pi);
  EXPECT_EQ(fast_atan2(-0.0f, -0.0f), -pi);
  EXPECT_EQ(fast_atan2(0.0f, -2.0f), pi);
  EXPECT_EQ(fast_atan2(-0.0f, -2.0f), -pi);
  EXPECT_EQ(fast_atan2(3.0f, 0.0f), half);
  EXPECT_EQ(fast_atan2(3.0f, -0.0f), half);
  EXPECT_EQ(fast_atan2(-3.0f, 0.0f), -half);
  EXPECT_TRUE(std::isnan(fast_atan2(NAN, 1.0f)));
  EXPECT_TRUE(std::isnan(fast_atan2(1.0f, NAN)));
}

}  // namespace
}  // namespace canyon
