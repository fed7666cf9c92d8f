#include "core/features/scan_lines.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/features/ring_of_tangent.hpp"
#include "core/math/fast_atan2.hpp"
#include "core/parallel/host_tasks.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr int kMaxRingField = 1024;  // a `ring` value at or above this is not a laser index
constexpr double kPi = M_PI;

bool finite(const Vec3f& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// A.3: the 3-D or horizontal range inside [min_range, max_range].
bool in_range(const Vec3f& p, const ScanLineParams& params) {
  const float planar = p.x * p.x + p.y * p.y;
  const float r = std::sqrt(params.horizontal_range ? planar : planar + p.z * p.z);
  return r >= params.min_range && r <= params.max_range;
}

// A.1's elevation tangent, as the originals divide before their atan.
float tangent(const Vec3f& p) { return p.z / std::sqrt(p.x * p.x + p.y * p.y); }

// The fan's ring lookup, kept by each thread from scan to scan (its thresholds take ~5k arctangents).
const RingOfTangent& ring_lookup(const ScanLineParams& params) {
  thread_local std::unique_ptr<RingOfTangent> lookup;
  if (!lookup || !lookup->built_for(params.ring_formula, params.fan))
    lookup = std::make_unique<RingOfTangent>(params.ring_formula, params.fan);
  return *lookup;
}

void check_params(const ScanLineParams& params) {
  const LidarFan& fan = params.fan;
  if (fan.rings < 1 || fan.rings > kMaxRingField)
    throw InputError("lidar fan: " + std::to_string(fan.rings) + " rings (expected 1 to 1024)");
  if (!(fan.upper_deg > fan.lower_deg))
    throw InputError("lidar fan: upper elevation " + std::to_string(fan.upper_deg) + " deg is not above the lower " +
                     std::to_string(fan.lower_deg) + " deg");
  if (!(params.scan_period > 0.0) || !std::isfinite(params.scan_period))
    throw InputError("scan lines: scan_period " + std::to_string(params.scan_period) + " s is not positive");
  if (std::isnan(params.min_range) || std::isnan(params.max_range))
    throw InputError("scan lines: the range filter bounds must not be NaN");
}

// A.2: the relative time of each point from its azimuth. The points are visited in input order and only those
// that got a ring update halfPassed, as in [LV]/[AL] where the ring test `continue`s before the azimuth.
// Floats with double constants, as the originals compute it. halfPassed turns true once, at the first point
// whose orientation passes start + pi; so each point's time follows from its own orientation and whether that
// point came after the turn, and the orientations can be computed on several threads. The originals' atan2f
// is fast_atan2 here, as accurate and a fifth of the cost.
class AzimuthClock {
 public:
  AzimuthClock(const Vec3f& first, const Vec3f& last) {
    start_ = -fast_atan2(first.y, first.x);
    end_ = -fast_atan2(last.y, last.x) + 2 * float(kPi);
    if (end_ - start_ > 3 * kPi)
      end_ -= 2 * kPi;
    else if (end_ - start_ < kPi)
      end_ += 2 * kPi;
  }

  static float orientation(const Vec3f& p) { return -fast_atan2(p.y, p.x); }

  // Whether the point of orientation `ori` sets halfPassed, when it is not yet set.
  bool turns(float ori) const { return before_turn(ori) - start_ > kPi; }

  // The two branches are if/else in the originals: the point that sets halfPassed is not shifted by 2 pi.
  float operator()(float ori, bool half_passed) const {
    if (!half_passed) {
      ori = before_turn(ori);
    } else {
      ori += 2 * kPi;
      if (ori < end_ - kPi * 3 / 2)
        ori += 2 * kPi;
      else if (ori > end_ + kPi / 2)
        ori -= 2 * kPi;
    }
    const float s = (ori - start_) / (end_ - start_);
    return std::clamp(s, 0.0f, 1.0f);
  }

 private:
  float before_turn(float ori) const {
    if (ori < start_ - kPi / 2)
      ori += 2 * kPi;
    else if (ori > start_ + kPi * 3 / 2)
      ori -= 2 * kPi;
    return ori;
  }

  float start_ = 0.0f, end_ = 0.0f;
};

// lio-mapping's PointToRing: a = 2 pi - atan2(y, x) wrapped into [0, 2 pi), s = (a - a_first) / 2 pi, also
// wrapped. It assumes a full turn per sweep and no start/end orientation.
class FullTurnClock {
 public:
  explicit FullTurnClock(const Vec3f& first) : start_(azimuth(first)) {}
  float operator()(const Vec3f& p) const {
    float rel = azimuth(p) - start_;
    if (rel < 0.0f) rel += 2 * kPi;
    return std::clamp(float(rel / (2 * kPi)), 0.0f, 1.0f);
  }

 private:
  static float azimuth(const Vec3f& p) {
    float a = 2 * kPi - fast_atan2(p.y, p.x);
    if (a >= 2 * kPi) a -= 2 * kPi;
    return a;
  }
  float start_;
};

// A point's own time: s = time / scan_period in [0, 1]. A NaN time counts as the sweep end (s = 1), the
// time every point gets when there is no clock at all (TimeRule::kNone, F-LOAM).
float field_time(double time, double scan_period) {
  if (std::isnan(time)) return 1.0f;
  return float(std::clamp(time / scan_period, 0.0, 1.0));
}

}  // namespace

LidarFan lidar_fan(const std::string& sensor) {
  if (sensor == "hdl32e") return {-30.67f, 10.67f, 32};
  if (sensor == "vlp16") return {-15.0f, 15.0f, 16};
  if (sensor == "hdl64e") return {-24.9f, 2.0f, 64};
  throw InputError("unknown lidar \"" + sensor + "\" (expected hdl32e, vlp16 or hdl64e)");
}

int ring_for_elevation(float elevation_deg, RingFormula formula, const LidarFan& fan) {
  const float factor = float(fan.rings - 1) / (fan.upper_deg - fan.lower_deg);
  float x = (elevation_deg - fan.lower_deg) * factor;
  if (formula == RingFormula::kLinearRounded) x += 0.5f;
  // int() truncates toward zero as in the originals, so x in (-1, 0) still gives ring 0: with the truncated
  // formula ring 0 also takes elevations up to one bin below the lower bound. The range test keeps the
  // conversion defined (NaN fails it too).
  if (!(x > -1.0f && x < float(fan.rings))) return -1;
  return int(x);
}

ScanLines make_scan_lines(const PointCloud& scan, const ScanLineParams& params, int threads) {
  check_params(params);
  const bool ring_field = params.use_ring_field && scan.has_ring();
  const bool time_field = params.use_time_field && scan.has_time();
  if (ring_field && scan.ring.size() != scan.size())
    throw InputError("scan: " + std::to_string(scan.ring.size()) + " ring values for " +
                     std::to_string(scan.size()) + " points");
  if (time_field && scan.time.size() != scan.size())
    throw InputError("scan: " + std::to_string(scan.time.size()) + " point times for " +
                     std::to_string(scan.size()) + " points");

  int rings = params.fan.rings;
  if (ring_field) {
    for (const uint16_t r : scan.ring) {
      if (r >= kMaxRingField)
        throw InputError("ring field value " + std::to_string(r) + " out of range (at most " +
                         std::to_string(kMaxRingField - 1) + ")");
      rings = std::max(rings, int(r) + 1);
    }
  }

  // First and last points that pass A.3: the azimuth clock's start and end orientations.
  const std::size_t n = scan.size();
  if (n > std::size_t(UINT32_MAX)) throw InputError("scan: " + std::to_string(n) + " points (at most 2^32 - 1)");
  auto valid = [&](std::size_t i) { return finite(scan.points[i]) && in_range(scan.points[i], params); };
  std::size_t first = 0;
  while (first < n && !valid(first)) ++first;
  if (first == n)
    throw InputError("scan: no point left after the range filter (" + std::to_string(n) + " points in)");
  std::size_t last = n - 1;
  while (!valid(last)) --last;
  const RingOfTangent* ring_of_tangent = ring_field ? nullptr : &ring_lookup(params);
  const bool azimuth = !time_field && params.time_rule == TimeRule::kAzimuth;
  const bool full_turn = !time_field && params.time_rule == TimeRule::kFullTurn;
  const AzimuthClock clock(scan.points[first], scan.points[last]);
  const FullTurnClock turn_clock(scan.points[first]);

  // Two passes over blocks of the input, side by side: the ring of every point (kNoRing when dropped), the
  // ring sizes per block and, for the azimuth clock, the orientations; then the times and a stable scatter by
  // ring, each block writing from its own offset in every ring.
  constexpr uint16_t kNoRing = 0xFFFF;
  constexpr std::size_t kBlockPoints = 8192;
  const std::size_t span = last + 1 - first;
  const std::size_t blocks = block_count(span, threads, kBlockPoints);
  const auto block_of = [&](std::size_t k) {
    const Block b = block(span, blocks, k);
    return Block{first + b.begin, first + b.end};
  };
  std::vector<uint16_t> ring_of(n, kNoRing);
  std::vector<float> orientation(azimuth ? n : 0);
  std::vector<std::size_t> count(blocks * std::size_t(rings), 0);  // count[k * rings + r]
  constexpr std::size_t kNoTurn = ~std::size_t(0);
  std::vector<std::size_t> turn_at(blocks, kNoTurn);  // the block's first point that would set halfPassed
  run_tasks(blocks, threads, [&](std::size_t k) {
    const Block b = block_of(k);
    // Counted in the thread's own array and copied once: neighbouring blocks' rows of `count` share cache
    // lines, and every firing adds to the first and last rings.
    thread_local std::vector<uint32_t> size;
    size.assign(std::size_t(rings), 0);
    std::size_t turn = kNoTurn;
    for (std::size_t i = b.begin; i < b.end; ++i) {
      const Vec3f& p = scan.points[i];
      if (!valid(i)) continue;
      const int r = ring_field ? int(scan.ring[i]) : (*ring_of_tangent)(tangent(p));
      if (r < 0) continue;
      ring_of[i] = uint16_t(r);
      ++size[std::size_t(r)];
      if (azimuth) {
        orientation[i] = AzimuthClock::orientation(p);
        if (turn == kNoTurn && clock.turns(orientation[i])) turn = i;
      }
    }
    std::copy(size.begin(), size.end(), count.begin() + std::ptrdiff_t(k) * rings);
    turn_at[k] = turn;
  });
  const std::size_t turn = *std::min_element(turn_at.begin(), turn_at.end());

  ScanLines lines;
  lines.begin.resize(std::size_t(rings));
  lines.end.resize(std::size_t(rings));
  std::vector<std::size_t> offset(count.size());  // where block k's points of ring r go
  std::size_t kept = 0;
  for (std::size_t r = 0; r < std::size_t(rings); ++r) {
    lines.begin[r] = kept;
    for (std::size_t k = 0; k < blocks; ++k) {
      offset[k * std::size_t(rings) + r] = kept;
      kept += count[k * std::size_t(rings) + r];
    }
    lines.end[r] = kept;
  }
  lines.dropped = n - kept;
  if (kept == 0)
    throw InputError("scan: no point left after the range filter and the ring assignment (" + std::to_string(n) +
                     " points in, none within the " + std::to_string(params.fan.rings) + "-ring fan)");
  lines.points.resize(kept);
  lines.ring.resize(kept);
  lines.s.resize(kept);
  run_tasks(blocks, threads, [&](std::size_t k) {
    const Block b = block_of(k);
    // The task's write positions in its thread's own array, not in `offset`, whose blocks lie side by side
    // (0.14 ms of the real HDL-32E scan's 1.05 ms on 2 threads); 32 bits, as n < 2^32 was checked.
    thread_local std::vector<uint32_t> at;
    at.assign(offset.begin() + std::ptrdiff_t(k) * rings, offset.begin() + std::ptrdiff_t(k + 1) * rings);
    Vec3f* const points = lines.points.data();
    uint16_t* const ring = lines.ring.data();
    float* const s = lines.s.data();
    for (std::size_t i = b.begin; i < b.end; ++i) {
      const uint16_t r = ring_of[i];
      if (r == kNoRing) continue;
      const std::size_t j = at[r]++;
      points[j] = scan.points[i];
      ring[j] = r;
      s[j] = time_field ? field_time(scan.time[i], params.scan_period)
                   : azimuth  ? clock(orientation[i], turn != kNoTurn && i > turn)
                   : full_turn ? turn_clock(scan.points[i])
                              : 1.0f;
    }
  });
  return lines;
}

}  // namespace canyon::features
