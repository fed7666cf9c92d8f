// Scan lines (shared/docs/loam-family.md, A.1-A.3): the ring formulas on the HDL-32E's real elevations, the
// azimuth clock of A.2 on a clockwise sweep, point times, the range filter and the ring grouping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#include <limits>
#include <set>

#include "core/features/scan_lines.hpp"
#include "core/math/fast_atan2.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

// The HDL-32E's laser elevations (user manual), lowest first: -30.67 + 4/3 k degrees rounded to 0.01.
const float kHdl32e[32] = {-30.67f, -29.33f, -28.00f, -26.67f, -25.33f, -24.00f, -22.67f, -21.33f,
                           -20.00f, -18.67f, -17.33f, -16.00f, -14.67f, -13.33f, -12.00f, -10.67f,
                           -9.33f,  -8.00f,  -6.67f,  -5.33f,  -4.00f,  -2.67f,  -1.33f,  0.00f,
                           1.33f,   2.67f,   4.00f,   5.33f,   6.67f,   8.00f,   9.33f,   10.67f};

Vec3f at(float range, float elevation_deg, float azimuth_rad) {
  const float w = elevation_deg * float(M_PI) / 180.0f;
  return {range * std::cos(w) * std::cos(azimuth_rad), range * std::cos(w) * std::sin(azimuth_rad),
          range * std::sin(w)};
}

// A Velodyne sweep in packet order: `columns` firings of the 32 lasers, turning clockwise seen from above
// (atan2(y, x) decreasing) from start_rad through one full turn.
PointCloud hdl32e_sweep(int columns, float start_rad) {
  PointCloud c;
  for (int col = 0; col < columns; ++col) {
    const float azimuth = start_rad - 2.0f * float(M_PI) * float(col) / float(columns);
    for (int k = 0; k < 32; ++k) c.points.push_back(at(10.0f + 0.1f * float(k), kHdl32e[k], azimuth));
  }
  return c;
}

ScanLineParams hdl32e_params() {
  ScanLineParams p;
  p.fan = lidar_fan("hdl32e");
  return p;
}

TEST(ScanLines, FanPresets) {
  const LidarFan h32 = lidar_fan("hdl32e"), v16 = lidar_fan("vlp16"), h64 = lidar_fan("hdl64e");
  EXPECT_EQ(h32.lower_deg, -30.67f);
  EXPECT_EQ(h32.upper_deg, 10.67f);
  EXPECT_EQ(h32.rings, 32);
  EXPECT_EQ(v16.lower_deg, -15.0f);
  EXPECT_EQ(v16.upper_deg, 15.0f);
  EXPECT_EQ(v16.rings, 16);
  EXPECT_EQ(h64.lower_deg, -24.9f);
  EXPECT_EQ(h64.upper_deg, 2.0f);
  EXPECT_EQ(h64.rings, 64);
  EXPECT_THROW(lidar_fan("os1-64"), InputError);
}

TEST(ScanLines, RoundedFormulaRecoversEveryHdl32eLaser) {
  const LidarFan fan = lidar_fan("hdl32e");
  for (int k = 0; k < 32; ++k) {
    for (const float noise : {0.0f, 0.3f, -0.3f})
      EXPECT_EQ(ring_for_elevation(kHdl32e[k] + noise, RingFormula::kLinearRounded, fan), k)
          << "laser " << k << " noise " << noise;
  }
  // Out of the fan: as int() truncates toward zero, rounded ring 0 reaches 1.5 bins (2 deg) below the fan,
  // the top ring half a bin above it.
  EXPECT_EQ(ring_for_elevation(-30.67f - 1.9f, RingFormula::kLinearRounded, fan), 0);
  EXPECT_EQ(ring_for_elevation(-30.67f - 2.1f, RingFormula::kLinearRounded, fan), -1);
  EXPECT_EQ(ring_for_elevation(10.67f + 0.7f, RingFormula::kLinearRounded, fan), -1);
  EXPECT_EQ(ring_for_elevation(std::numeric_limits<float>::quiet_NaN(), RingFormula::kLinearRounded, fan), -1);
}

// A.1's NOTE, measured: with truncation every laser's nominal elevation sits within 0.005 ring of a bin edge,
// so a hundredth of a degree decides between ring k and k-1. On the manual's elevations 15 of the 32 lasers
// fall just below their edge and share ring k-1 with their lower neighbour; -0.3 deg of noise moves every laser
// but the lowest down one ring (and int() truncates -0.22 to ring 0, so lasers 0 and 1 share ring 0 and ring 31
// is empty), +0.3 deg puts every laser on its own ring.
TEST(ScanLines, TruncatedFormulaPutsNominalElevationsOnBinEdges) {
  const LidarFan fan = lidar_fan("hdl32e");
  const float factor = float(fan.rings - 1) / (fan.upper_deg - fan.lower_deg);
  std::set<int> below_edge;
  for (int k = 0; k < 32; ++k) {
    const float x = (kHdl32e[k] - fan.lower_deg) * factor;
    EXPECT_NEAR(x, float(k), 0.005f) << "laser " << k;
    const int ring = ring_for_elevation(kHdl32e[k], RingFormula::kLinearTruncated, fan);
    ASSERT_TRUE(ring == k || ring == k - 1) << "laser " << k << " ring " << ring;
    if (ring == k - 1) below_edge.insert(k);
    EXPECT_EQ(ring_for_elevation(kHdl32e[k] + 0.3f, RingFormula::kLinearTruncated, fan), k) << k;
    EXPECT_EQ(ring_for_elevation(kHdl32e[k] - 0.3f, RingFormula::kLinearTruncated, fan), std::max(k - 1, 0)) << k;
  }
  EXPECT_EQ(below_edge, (std::set<int>{3, 6, 9, 12, 15, 17, 18, 20, 21, 23, 24, 26, 27, 29, 30}));
}

TEST(ScanLines, RingFormulaTruncatesTowardZeroLikeInt) {
  const LidarFan fan = lidar_fan("hdl32e");
  const float bin = (fan.upper_deg - fan.lower_deg) / float(fan.rings - 1);  // 1.3335 deg
  // x = -0.4: int(-0.4) = 0, so ring 0 reaches a whole bin below the lower bound...
  EXPECT_EQ(ring_for_elevation(fan.lower_deg - 0.4f * bin, RingFormula::kLinearTruncated, fan), 0);
  EXPECT_EQ(ring_for_elevation(fan.lower_deg - 1.1f * bin, RingFormula::kLinearTruncated, fan), -1);
  // ...and for the rounded formula x = -0.4 + 0.5 > 0; x = -0.9 is int 0 as well, -1.1 is out.
  EXPECT_EQ(ring_for_elevation(fan.lower_deg - 1.4f * bin, RingFormula::kLinearRounded, fan), 0);
  EXPECT_EQ(ring_for_elevation(fan.lower_deg - 1.6f * bin, RingFormula::kLinearRounded, fan), -1);
  // The top: ring 31 holds x in [31, 32) truncated, [30.5, 31.5) rounded.
  EXPECT_EQ(ring_for_elevation(fan.upper_deg + 0.9f * bin, RingFormula::kLinearTruncated, fan), 31);
  EXPECT_EQ(ring_for_elevation(fan.upper_deg + 1.1f * bin, RingFormula::kLinearTruncated, fan), -1);
  EXPECT_EQ(ring_for_elevation(fan.upper_deg + 0.4f * bin, RingFormula::kLinearRounded, fan), 31);
  EXPECT_EQ(ring_for_elevation(fan.upper_deg + 0.6f * bin, RingFormula::kLinearRounded, fan), -1);
}

TEST(ScanLines, GroupsByRingInInputOrder) {
  const PointCloud sweep = hdl32e_sweep(100, 1.0f);
  const ScanLines lines = make_scan_lines(sweep, hdl32e_params());
  ASSERT_EQ(lines.rings(), 32);
  ASSERT_EQ(lines.size(), sweep.size());
  EXPECT_EQ(lines.dropped, 0u);
  for (int r = 0; r < 32; ++r) {
    ASSERT_EQ(lines.end[r] - lines.begin[r], 100u) << r;
    if (r > 0) EXPECT_EQ(lines.begin[r], lines.end[r - 1]);
    for (std::size_t i = lines.begin[r]; i < lines.end[r]; ++i) {
      const std::size_t col = i - lines.begin[r];
      EXPECT_EQ(lines.ring[i], r);
      // Laser r of column col, in firing order.
      const Vec3f& want = sweep.points[col * 32 + std::size_t(r)];
      EXPECT_EQ(lines.points[i].x, want.x);
      EXPECT_EQ(lines.points[i].y, want.y);
    }
  }
}

TEST(ScanLines, DropsNonFiniteAndOutOfRangeAndOutOfFan) {
  PointCloud c;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  c.points = {at(10.0f, 0.0f, 0.5f),  {nan, 1.0f, 1.0f},      {1.0f, inf, 1.0f}, {0.0f, 0.0f, 0.0f},
              at(0.5f, 0.0f, 0.4f),   at(10.0f, 45.0f, 0.3f), at(50.0f, -20.0f, 0.2f),
              {0.2f, 0.0f, 2.0f}};  // 2 m range, but 0.2 m horizontally
  ScanLineParams p = hdl32e_params();
  p.min_range = 1.0f;
  p.max_range = 40.0f;
  ScanLines lines = make_scan_lines(c, p);
  // Kept: the first point only (ring 23); the last is 2 m away in 3-D but at 84 deg, outside the fan.
  EXPECT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines.dropped, 7u);
  EXPECT_EQ(lines.ring[0], 23);
  for (int r = 0; r < 32; ++r)
    if (r != 23) EXPECT_EQ(lines.begin[r], lines.end[r]) << r;

  // The horizontal range of F-LOAM drops the last point too; with a ring field it would have been kept.
  c.ring = {23, 0, 0, 0, 0, 40, 3, 5};
  lines = make_scan_lines(c, p);
  EXPECT_EQ(lines.size(), 3u);  // rings 23, 40 (the 45 deg point) and 5
  EXPECT_EQ(lines.rings(), 41);
  p.horizontal_range = true;
  lines = make_scan_lines(c, p);
  EXPECT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines.dropped, 6u);
}

TEST(ScanLines, RingFieldWinsAndIsChecked) {
  PointCloud c = hdl32e_sweep(10, 0.0f);
  for (std::size_t i = 0; i < c.size(); ++i) c.ring.push_back(uint16_t(31 - i % 32));  // reversed on purpose
  ScanLines lines = make_scan_lines(c, hdl32e_params());
  ASSERT_EQ(lines.rings(), 32);
  EXPECT_EQ(lines.points[lines.begin[0]].z, c.points[31].z);  // ring 0 is the field's, the top laser

  ScanLineParams p = hdl32e_params();
  p.use_ring_field = false;
  lines = make_scan_lines(c, p);
  EXPECT_EQ(lines.points[lines.begin[0]].z, c.points[0].z);

  c.ring[5] = 1024;
  try {
    make_scan_lines(c, hdl32e_params());
    FAIL() << "a ring value of 1024 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ring field value 1024 out of range"), std::string::npos) << e.what();
  }
}

TEST(ScanLines, NoPointLeftIsAnInputError) {
  PointCloud c;
  c.points = {{0.0f, 0.0f, 0.0f}, {std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f}};
  EXPECT_THROW(make_scan_lines(c, hdl32e_params()), InputError);
  c.points = {at(10.0f, 60.0f, 0.0f)};  // in range, outside every ring
  EXPECT_THROW(make_scan_lines(c, hdl32e_params()), InputError);
  EXPECT_THROW(make_scan_lines(PointCloud{}, hdl32e_params()), InputError);
}

// A.2 on a clockwise sweep: s runs from 0 at the first column to 1 at the last, monotonic, for a start
// anywhere around the circle (the halfPassed logic unwraps the +-pi jump of atan2).
TEST(ScanLines, AzimuthClockRunsOverTheSweep) {
  for (const float start : {0.0f, 1.0f, 3.0f, -2.5f}) {
    const int columns = 1800;
    const ScanLines lines = make_scan_lines(hdl32e_sweep(columns, start), hdl32e_params());
    for (int r = 0; r < 32; ++r) {
      const std::size_t b = lines.begin[r], e = lines.end[r];
      ASSERT_EQ(e - b, std::size_t(columns));
      EXPECT_NEAR(lines.s[b], 0.0f, 1e-6f) << "start " << start << " ring " << r;
      EXPECT_NEAR(lines.s[e - 1], 1.0f, 1e-6f) << "start " << start << " ring " << r;
      for (std::size_t i = b + 1; i < e; ++i) {
        ASSERT_GE(lines.s[i], lines.s[i - 1]) << "start " << start << " ring " << r << " column " << i - b;
        // Uniform turning: s follows the column within float precision.
        ASSERT_NEAR(lines.s[i], float(i - b) / float(columns - 1), 2e-4f) << "start " << start;
      }
    }
  }
}

// A.2's loop as loam_velodyne and A-LOAM write it, one point after another in input order, against
// make_scan_lines (which finds the half-turn first and then times the points on several threads), on a
// sweep whose azimuths jitter back and forth, so that the wrap-arounds of both branches and the point that
// sets halfPassed (not shifted by 2 pi) all occur. The loop takes the arctangent canyon uses for the
// originals' atan2f, fast_atan2 (tests/math/test_fast_atan2.cpp checks it against the exact one).
TEST(ScanLines, AzimuthClockMatchesTheOriginalLoop) {
  const double pi = M_PI;
  PointCloud sweep = hdl32e_sweep(1200, 2.0f);
  uint32_t state = 12345;
  for (Vec3f& p : sweep.points) {
    state = state * 1664525u + 1013904223u;
    const float jitter = 0.6f * (float(state >> 8) / float(1 << 24) - 0.5f);  // +-0.3 rad
    const float c = std::cos(jitter), s = std::sin(jitter);
    p = {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
  }
  // The last point 0.8 pi past the first one's azimuth (a sweep of 1.4 turns): then the point that sets
  // halfPassed gets another time in the first branch than it would in the second.
  const Vec3f first = sweep.points.front();
  const float start = -fast_atan2(first.y, first.x);
  sweep.points.back() = at(13.1f, kHdl32e[31], -(start + 0.8f * float(pi)));
  const Vec3f last = sweep.points.back();
  float end = -fast_atan2(last.y, last.x) + 2 * float(pi);
  if (end - start > 3 * pi)
    end -= 2 * pi;
  else if (end - start < pi)
    end += 2 * pi;
  bool half_passed = false;
  std::vector<std::vector<float>> expected(32);
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    float ori = -fast_atan2(sweep.points[i].y, sweep.points[i].x);
    if (!half_passed) {
      if (ori < start - pi / 2)
        ori += 2 * pi;
      else if (ori > start + pi * 3 / 2)
        ori -= 2 * pi;
      if (ori - start > pi) half_passed = true;
    } else {
      ori += 2 * pi;
      if (ori < end - pi * 3 / 2)
        ori += 2 * pi;
      else if (ori > end + pi / 2)
        ori -= 2 * pi;
    }
    expected[i % 32].push_back(std::clamp((ori - start) / (end - start), 0.0f, 1.0f));
  }
  for (int threads : {1, 2, 5}) {
    const ScanLines lines = make_scan_lines(sweep, hdl32e_params(), threads);
    for (int r = 0; r < 32; ++r) {
      const std::vector<float> s(lines.s.begin() + long(lines.begin[r]), lines.s.begin() + long(lines.end[r]));
      ASSERT_EQ(s, expected[r]) << "ring " << r << ", " << threads << " threads";
    }
  }
}

// lio-mapping's clock (A.2 item 4): the azimuth turned since the first point over a full turn, so a sweep
// of 1800 columns of 0.2 degrees ends at s = 1799/1800, whatever the start.
TEST(ScanLines, FullTurnClockCountsTheAzimuthTurned) {
  for (const float start : {0.0f, 1.0f, 3.0f, -2.5f}) {
    const int columns = 1800;
    ScanLineParams p = hdl32e_params();
    p.time_rule = TimeRule::kFullTurn;
    const ScanLines lines = make_scan_lines(hdl32e_sweep(columns, start), p);
    for (int r = 0; r < 32; ++r) {
      const std::size_t b = lines.begin[r], e = lines.end[r];
      EXPECT_NEAR(lines.s[b], 0.0f, 1e-5f) << "start " << start;
      for (std::size_t i = b; i < e; ++i) {
        ASSERT_NEAR(lines.s[i], float(i - b) / float(columns), 2e-4f) << "start " << start << " column " << i - b;
      }
    }
  }
}

TEST(ScanLines, TimeFieldWinsOverTheAzimuth) {
  PointCloud c = hdl32e_sweep(8, 0.0f);
  for (std::size_t i = 0; i < c.size(); ++i) c.time.push_back(0.1 * double(c.size() - 1 - i) / double(c.size()));
  c.time[32] = -0.01;                                       // clamped to 0
  c.time[33] = 0.5;                                         // clamped to 1
  c.time[34] = std::numeric_limits<double>::quiet_NaN();    // no usable time: the sweep end
  ScanLines lines = make_scan_lines(c, hdl32e_params());
  // Ring 0 holds points 0, 32, 64, ...; ring 1 holds 1, 33, ...; ring 2 holds 2, 34, ...
  EXPECT_NEAR(lines.s[lines.begin[0]], c.time[0] / 0.1, 1e-6);
  EXPECT_NEAR(lines.s[lines.begin[0] + 2], c.time[64] / 0.1, 1e-6);
  EXPECT_EQ(lines.s[lines.begin[0] + 1], 0.0f);
  EXPECT_EQ(lines.s[lines.begin[1] + 1], 1.0f);
  EXPECT_EQ(lines.s[lines.begin[2] + 1], 1.0f);

  ScanLineParams p = hdl32e_params();
  p.use_time_field = false;
  lines = make_scan_lines(c, p);
  EXPECT_EQ(lines.s[lines.begin[0]], 0.0f);  // the azimuth clock again
  EXPECT_NEAR(lines.s[lines.end[0] - 1], 1.0f, 1e-6f);

  p.time_rule = TimeRule::kNone;
  lines = make_scan_lines(c, p);
  for (const float s : lines.s) EXPECT_EQ(s, 1.0f);
}

}  // namespace
}  // namespace canyon::features
