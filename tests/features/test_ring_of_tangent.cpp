// The ring lookup by tangent thresholds against A.1's formula evaluated directly: every float within 300
// ulps of each threshold, a million random tangents over the fans' span, and random bit patterns (infinities,
// NaN, subnormals), for both ring formulas on the three fans and odd ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "core/features/ring_of_tangent.hpp"

namespace canyon::features {
namespace {

int formula(float t, RingFormula f, const LidarFan& fan) { return ring_for_elevation(elevation_of_tangent(t), f, fan); }

float next_up(float t) { return std::nextafter(t, INFINITY); }
float next_down(float t) { return std::nextafter(t, -INFINITY); }

void expect_formula_everywhere(RingFormula f, const LidarFan& fan, bool thresholds = true) {
  const RingOfTangent lookup(f, fan);
  EXPECT_EQ(lookup.by_thresholds(), thresholds) << fan.rings << " rings";
  // Each change of ring in the span, found by stepping the tangent, and the floats around it.
  std::vector<float> edges;
  const float lo = std::tan((fan.lower_deg - 5.0f) * float(M_PI) / 180.0f);
  const float hi = std::tan((fan.upper_deg + 5.0f) * float(M_PI) / 180.0f);
  int last = formula(lo, f, fan);
  for (float t = lo; t < hi; t += 1e-4f) {
    const int ring = formula(t, f, fan);
    if (ring != last) edges.push_back(t);
    last = ring;
  }
  EXPECT_GE(edges.size(), std::size_t(fan.rings - 1));
  std::size_t checked = 0;
  for (float edge : edges) {
    float t = edge;
    for (int k = 0; k < 400; ++k) t = next_down(t);
    for (int k = 0; k < 800; ++k, t = next_up(t), ++checked) {
      ASSERT_EQ(lookup(t), formula(t, f, fan)) << "t = " << t;
    }
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> span(2.0f * lo, 2.0f * hi);
  for (int k = 0; k < 1000000; ++k) {
    const float t = span(rng);
    ASSERT_EQ(lookup(t), formula(t, f, fan)) << "t = " << t;
  }
  std::uniform_int_distribution<uint32_t> bits;
  for (int k = 0; k < 200000; ++k) {
    const uint32_t u = bits(rng);
    float t;
    std::memcpy(&t, &u, sizeof t);
    ASSERT_EQ(lookup(t), formula(t, f, fan)) << "bits " << u;
  }
  for (float t : {INFINITY, -INFINITY, NAN, 0.0f, -0.0f, 1e-30f, -1e-30f}) EXPECT_EQ(lookup(t), formula(t, f, fan));
  EXPECT_EQ(checked, 800 * edges.size());
}

TEST(RingOfTangent, EqualsTheFormulaOnTheThreeFans) {
  for (const char* sensor : {"hdl32e", "vlp16", "hdl64e"}) {
    for (RingFormula f : {RingFormula::kLinearRounded, RingFormula::kLinearTruncated}) {
      SCOPED_TRACE(sensor);
      expect_formula_everywhere(f, lidar_fan(sensor));
    }
  }
}

TEST(RingOfTangent, EqualsTheFormulaOnAnOddFan) {
  expect_formula_everywhere(RingFormula::kLinearRounded, LidarFan{-2.0f, 40.0f, 7});
  expect_formula_everywhere(RingFormula::kLinearTruncated, LidarFan{-60.0f, -10.0f, 128});
}

// One ring: the formula's factor is 0 and every finite elevation is ring 0, even straight up, so no
// threshold ends the fan and the lookup evaluates the formula itself.
TEST(RingOfTangent, OneRingFallsBackToTheFormula) {
  expect_formula_everywhere(RingFormula::kLinearRounded, LidarFan{-1.0f, 1.0f, 1}, false);
}

TEST(RingOfTangent, AFanAcrossTheHorizon) {
  expect_formula_everywhere(RingFormula::kLinearTruncated, LidarFan{-45.0f, 45.0f, 64});
}

}  // namespace
}  // namespace canyon::features
