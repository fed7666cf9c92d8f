// LeGO-LOAM's features (shared/docs/loam-family.md B.1-B.4 with LG's rules) on hand-made segmented clouds:
// the range curvature, edges from non-ground and flats from ground points, the column-gap suppression, the
// occlusion and parallel masks and the flat-break quirk.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/features/lego_features.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

// A one-row segmented cloud from ranges, columns and ground flags (x = index, so points identify themselves).
SegmentedCloud hand_cloud(const std::vector<float>& range, const std::vector<int>& column,
                          const std::vector<uint8_t>& ground) {
  SegmentedCloud c;
  for (std::size_t i = 0; i < range.size(); ++i) {
    c.points.push_back(Vec3f{float(i), 0.0f, 0.0f});
    c.range.push_back(range[i]);
    c.column.push_back(uint16_t(column[i]));
    c.ground.push_back(ground[i]);
    c.row.push_back(0);
    c.s.push_back(0.5f);
  }
  c.row_start = {5};
  c.row_end = {int(range.size()) - 6};
  return c;
}

std::vector<int> consecutive_columns(std::size_t n) {
  std::vector<int> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = int(i);
  return c;
}

TEST(LegoFeatures, RangeCurvatureIsTheFormula) {
  const std::vector<float> r = {1, 2, 3, 4, 5, 10, 6, 7, 8, 9, 11, 3};
  // i = 5: neighbours 1+2+3+4+5+6+7+8+9+11 = 56, 56 - 100 = -44 -> 1936.
  EXPECT_FLOAT_EQ(range_curvature(r, 5), 1936.0f);
  // i = 6: 2+3+4+5+10+7+8+9+11+3 = 62, 62 - 60 = 2 -> 4.
  EXPECT_FLOAT_EQ(range_curvature(r, 6), 4.0f);
  EXPECT_THROW(range_curvature(r, 4), InputError);
  EXPECT_THROW(range_curvature(r, 7), InputError);

  SegmentedCloud c = hand_cloud(r, consecutive_columns(r.size()), std::vector<uint8_t>(r.size(), 0));
  LegoFeatureExtractor x;
  LegoFeatures out;
  x.extract(c, out);
  EXPECT_FLOAT_EQ(x.curvature()[5], 1936.0f);
  EXPECT_FLOAT_EQ(x.curvature()[6], 4.0f);
  EXPECT_TRUE(std::isnan(x.curvature()[4]));
}

TEST(LegoFeatures, EdgesOnlyFromNonGroundFlatsOnlyFromGround) {
  // 120 points: kinks in range (curvature 9 at the kink) every 20 points, ground flags on the second half.
  const std::size_t n = 120;
  std::vector<float> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = int(i % 20);
    r[i] = 10.0f + 0.1f * float(std::abs(k - 10));
  }
  std::vector<uint8_t> ground(n, 0);
  for (std::size_t i = n / 2; i < n; ++i) ground[i] = 1;
  // Flat ranges at the ground half's starts so that it has flats too.
  for (std::size_t i = 60; i < 75; ++i) r[i] = 11.0f;
  const SegmentedCloud c = hand_cloud(r, consecutive_columns(n), ground);
  LegoFeatureExtractor x;
  LegoFeatures out;
  x.extract(c, out);
  ASSERT_FALSE(out.features.less_sharp.empty());
  ASSERT_FALSE(out.features.flat.empty());
  for (const Vec3f& q : out.features.less_sharp.points) {
    const std::size_t i = std::size_t(q.x);
    EXPECT_FALSE(ground[i]) << i;
    EXPECT_GT(x.curvature()[i], 0.1f) << i;
  }
  for (const Vec3f& q : out.features.flat.points) {
    const std::size_t i = std::size_t(q.x);
    EXPECT_TRUE(ground[i]) << i;
    EXPECT_LT(x.curvature()[i], 0.1f) << i;
  }
  // Curvature 9 at the non-ground kinks 10, 30, 50: each is a sharp point.
  std::set<std::size_t> sharp;
  for (const Vec3f& q : out.features.sharp.points) sharp.insert(std::size_t(q.x));
  for (const std::size_t kink : {10u, 30u, 50u}) {
    EXPECT_NEAR(x.curvature()[kink], 9.0f, 1e-3f);
    EXPECT_EQ(sharp.count(kink), 1u) << kink;
  }
  EXPECT_EQ(sharp.count(70u) + sharp.count(90u) + sharp.count(110u), 0u);  // ground kinks
  EXPECT_LE(out.features.sharp.size(), 6u * 2u);
  EXPECT_LE(out.features.flat.size(), 6u * 4u);
  for (const float ring : out.features.less_flat.ring) EXPECT_EQ(ring, 0.0f);
}

TEST(LegoFeatures, SuppressionStopsAtAColumnGapOfMoreThanTen) {
  // One spike (no B.3 tests) at i = 20; the column gap between 22 and 23 is 11, between 17 and 18 exactly 10.
  const std::size_t n = 60;
  std::vector<float> r(n, 10.0f);
  r[20] = 12.0f;
  std::vector<int> col = consecutive_columns(n);
  for (std::size_t i = 23; i < n; ++i) col[i] += 10;  // 22 -> 23: gap 11
  for (std::size_t i = 0; i <= 17; ++i) col[i] -= 9;  // 17 -> 18: gap 10
  LegoFeatureParams p;
  p.reject_occluded = false;
  p.reject_parallel = false;
  p.regions = 1;
  p.less_sharp = 1;
  p.sharp = 1;
  const SegmentedCloud c = hand_cloud(r, col, std::vector<uint8_t>(n, 0));
  LegoFeatureExtractor x(p);
  LegoFeatures out;
  x.extract(c, out);
  ASSERT_EQ(out.features.sharp.size(), 1u);
  EXPECT_EQ(out.features.sharp.points[0].x, 20.0f);
  const auto& picked = x.picked();
  for (std::size_t i = 15; i <= 22; ++i) EXPECT_TRUE(picked[i]) << i;  // 15..19 and 21, 22 (gap 10 passes)
  EXPECT_FALSE(picked[23]);                                            // gap 11 stops the walk
  EXPECT_FALSE(picked[14]);                                            // span 5
}

TEST(LegoFeatures, OcclusionAndParallelMasks) {
  const std::size_t n = 40;
  std::vector<float> r(n, 10.0f);
  for (std::size_t i = 21; i < n; ++i) r[i] = 5.0f;  // far (20) -> near (21): masks 15..20
  r[10] = 10.25f;  // both neighbours differ by > 2% (but < 0.3 m): parallel mask on 10 only
  const SegmentedCloud c = hand_cloud(r, consecutive_columns(n), std::vector<uint8_t>(n, 0));
  LegoFeatureExtractor x;
  LegoFeatures out;
  x.extract(c, out);
  const auto& rej = x.rejected();
  for (std::size_t i = 15; i <= 20; ++i) EXPECT_TRUE(rej[i]) << i;
  EXPECT_FALSE(rej[14]);
  EXPECT_FALSE(rej[21]);
  EXPECT_TRUE(rej[10]);
  EXPECT_FALSE(rej[9]);  // one neighbour at the same range
  // The same step 11 columns apart is no occlusion.
  std::vector<int> col = consecutive_columns(n);
  for (std::size_t i = 21; i < n; ++i) col[i] += 10;
  LegoFeatureExtractor y;
  y.extract(hand_cloud(r, col, std::vector<uint8_t>(n, 0)), out);
  EXPECT_FALSE(y.rejected()[15]);
  // Near -> far masks i+1..i+6.
  std::vector<float> r2(n, 5.0f);
  for (std::size_t i = 21; i < n; ++i) r2[i] = 10.0f;
  LegoFeatureExtractor z;
  z.extract(hand_cloud(r2, consecutive_columns(n), std::vector<uint8_t>(n, 0)), out);
  for (std::size_t i = 21; i <= 26; ++i) EXPECT_TRUE(z.rejected()[i]) << i;
  EXPECT_FALSE(z.rejected()[27]);
}

TEST(LegoFeatures, FlatBreakQuirk) {
  // A ground row of equal ranges: every curvature is 0. With the break, the 4th flat masks nothing.
  const std::size_t n = 60;
  const SegmentedCloud c = hand_cloud(std::vector<float>(n, 10.0f), consecutive_columns(n), std::vector<uint8_t>(n, 1));
  LegoFeatureParams p;
  p.regions = 1;
  LegoFeatureExtractor with(p);
  LegoFeatures out;
  with.extract(c, out);
  ASSERT_EQ(out.features.flat.size(), 4u);
  const std::size_t fourth = std::size_t(out.features.flat.points[3].x);
  EXPECT_FALSE(with.picked()[fourth + 1]);
  p.flat_break_before_mask = false;
  LegoFeatureExtractor without(p);
  without.extract(c, out);
  EXPECT_TRUE(without.picked()[std::size_t(out.features.flat.points[3].x) + 1]);
}

}  // namespace
}  // namespace canyon::features
