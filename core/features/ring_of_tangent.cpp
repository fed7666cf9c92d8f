#include "core/features/ring_of_tangent.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace canyon::features {
namespace {

// The floats in their numeric order as unsigned integers (-inf lowest, +inf highest, NaN outside both).
uint32_t ordered(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

float from_ordered(uint32_t k) {
  const uint32_t u = (k & 0x80000000u) ? (k & 0x7fffffffu) : ~k;
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// Floats each side of a threshold whose order is checked.
constexpr uint32_t kCheckedUlps = 64;

}  // namespace

float elevation_of_tangent(float t) { return float(std::atan(t) * 180.0 / M_PI); }

int RingOfTangent::level(float t) const {
  const float e = elevation_of_tangent(t);
  const int ring = ring_for_elevation(e, formula_, fan_);
  if (ring >= 0) return ring;
  return e > 0.5f * (fan_.lower_deg + fan_.upper_deg) ? rings_ : -1;
}

RingOfTangent::RingOfTangent(RingFormula formula, const LidarFan& fan)
    : formula_(formula), fan_(fan), rings_(fan.rings) {
  if (rings_ < 1 || rings_ > kMaxRings) {
    by_thresholds_ = false;
    return;
  }
  const uint32_t lowest = ordered(-INFINITY), highest = ordered(INFINITY);
  for (int r = 0; r <= rings_; ++r) {
    // level(-inf) = -1 < r <= rings_ = level(+inf): the first float of level >= r lies in (lowest, highest].
    uint32_t below = lowest, at = highest;
    while (at - below > 1) {
      const uint32_t mid = below + (at - below) / 2;
      (level(from_ordered(mid)) >= r ? at : below) = mid;
    }
    first_[std::size_t(r)] = from_ordered(at);
    for (uint32_t k = at > lowest + kCheckedUlps ? at - kCheckedUlps : lowest; k < at; ++k) {
      if (level(from_ordered(k)) >= r) by_thresholds_ = false;
    }
    for (uint32_t k = at; k < at + kCheckedUlps && k <= highest; ++k) {
      if (level(from_ordered(k)) < r) by_thresholds_ = false;
    }
  }
  const float lo = first_[0], hi = first_[std::size_t(rings_)];
  if (!by_thresholds_ || !std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
    by_thresholds_ = false;
    return;
  }
  bin_origin_ = lo;
  bin_scale_ = float(kBins) / (hi - lo);
  int l = 0;
  for (int b = 0; b < kBins; ++b) {
    const float t = lo + float(b) / bin_scale_;
    while (l + 1 < rings_ && first_[std::size_t(l + 1)] <= t) ++l;
    bin_level_[std::size_t(b)] = int16_t(l);
  }
}

int RingOfTangent::by_formula(float t) const { return ring_for_elevation(elevation_of_tangent(t), formula_, fan_); }

}  // namespace canyon::features
