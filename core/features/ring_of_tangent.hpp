#pragma once
// A.1's ring formula without an arctangent per point. The ring of a point is a step function of its
// elevation tangent t = z / |xy| that never falls as t grows (atan, the scaling and the truncation all keep
// order), so it is fixed by the smallest t of each ring: found once for a fan by bisection over the floats,
// and each point's ring is then read off those thresholds. The answer is the formula's to the bit; where
// the float arctangent would not keep order within 64 ulps of a threshold the formula is evaluated instead.
#include <algorithm>
#include <array>
#include <cstdint>

#include "core/features/scan_lines.hpp"

namespace canyon::features {

// The elevation A.1's formula sees for tangent t: the originals' float(atan(t) * 180 / pi).
float elevation_of_tangent(float t);

class RingOfTangent {
 public:
  RingOfTangent(RingFormula formula, const LidarFan& fan);
  // ring_for_elevation(elevation_of_tangent(t), formula, fan): -1 outside the fan, and for a NaN t. Inline: it
  // runs once a point in the scan lines' first pass.
  int operator()(float t) const {
    if (!by_thresholds_) return by_formula(t);
    // Outside the fan, and NaN (which fails both tests).
    if (!(t >= first_[0] && t < first_[std::size_t(rings_)])) return -1;
    const int b = std::clamp(int((t - bin_origin_) * bin_scale_), 0, kBins - 1);
    int l = bin_level_[std::size_t(b)];
    // The ring with first_[l] <= t < first_[l + 1], from the bin's guess.
    while (l + 1 < rings_ && first_[std::size_t(l + 1)] <= t) ++l;
    while (l > 0 && first_[std::size_t(l)] > t) --l;
    return l;
  }
  // Whether the thresholds are used (false: every point evaluates the formula).
  bool by_thresholds() const { return by_thresholds_; }
  bool built_for(RingFormula formula, const LidarFan& fan) const {
    return formula == formula_ && fan.lower_deg == fan_.lower_deg && fan.upper_deg == fan_.upper_deg &&
           fan.rings == fan_.rings;
  }

 private:
  // The formula's value for t with both outsides told apart: -1 below the fan, rings_ above it.
  int level(float t) const;
  int by_formula(float t) const;

  static constexpr int kMaxRings = 1024;
  static constexpr int kBins = 2048;
  RingFormula formula_;
  LidarFan fan_;
  int rings_;
  bool by_thresholds_ = true;
  // first_[r]: the least t of level r, for r = 0 .. rings_ (rings_: the first t above the fan).
  std::array<float, kMaxRings + 1> first_;
  // The level at the low edge of each of kBins equal bins of t over [first_[0], first_[rings_]): a start
  // the lookup corrects by at most a step or two.
  std::array<int16_t, kBins> bin_level_;
  float bin_origin_ = 0.0f, bin_scale_ = 0.0f;
};

}  // namespace canyon::features
