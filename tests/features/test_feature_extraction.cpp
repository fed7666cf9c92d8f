// Feature extraction on constructed rings (shared/docs/loam-family.md, B.1-B.4, B.6): curvature, flats on a
// plane, edges at a corner, the occlusion and parallel masks, quotas and neighbour suppression, the region
// formulas, A-LOAM's flat-break quirk, F-LOAM's sectors and the less-flat voxel grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "core/features/feature_extraction.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kDeg = float(M_PI) / 180.0f;

// Scan lines straight from rings of points (each ring in firing order); every point at s = 0.5.
ScanLines lines_of(const std::vector<std::vector<Vec3f>>& rings) {
  ScanLines l;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    l.begin.push_back(l.points.size());
    for (const Vec3f& p : rings[r]) {
      l.points.push_back(p);
      l.ring.push_back(uint16_t(r));
      l.s.push_back(0.5f);
    }
    l.end.push_back(l.points.size());
  }
  return l;
}

// The indices in `lines` of a feature cloud's points (exact coordinates; the constructed points are distinct).
std::set<std::size_t> indices(const ScanLines& lines, const FeatureCloud& cloud) {
  std::set<std::size_t> out;
  for (const Vec3f& q : cloud.points) {
    std::size_t i = 0;
    while (i < lines.size() && !(lines.points[i].x == q.x && lines.points[i].y == q.y && lines.points[i].z == q.z)) ++i;
    EXPECT_LT(i, lines.size()) << "feature point (" << q.x << ", " << q.y << ", " << q.z << ") is not an input point";
    out.insert(i);
  }
  return out;
}

std::set<std::size_t> range_set(std::size_t lo, std::size_t hi) {  // [lo, hi]
  std::set<std::size_t> s;
  for (std::size_t i = lo; i <= hi; ++i) s.insert(i);
  return s;
}

ExtractionParams no_rejection() {
  ExtractionParams p;
  p.reject_occluded = p.reject_parallel = false;
  p.less_flat_leaf = 0.0f;
  return p;
}

// A curve whose curvature we know: x = 0.05 i, y = a (i - i0)^3, z = 10. Its B.1 value is (330 a (i - i0))^2
// (the sum of (i+j-i0)^3 + (i-j-i0)^3 - 2 (i-i0)^3 over j = 1..5 is 6 (i-i0) * 55), so it grows with |i - i0|.
std::vector<Vec3f> cubic(std::size_t n, double a, double i0) {
  std::vector<Vec3f> ring;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = double(i) - i0;
    ring.push_back(Vec3f{float(0.05 * (double(i) - 35.0)), float(a * d * d * d), 10.0f});
  }
  return ring;
}

TEST(Curvature, MatchesTheFormulaOnHandComputedValues) {
  std::vector<Vec3f> p;
  for (int j = 0; j <= 10; ++j) p.push_back(Vec3f{float(j), 0.0f, 0.0f});
  EXPECT_EQ(curvature(p, 5), 0.0f);  // a straight, evenly spaced line
  p[5].y = 1.0f;                      // sum of the others (50, 0, 0) - 10 (5, 1, 0) = (0, -10, 0)
  EXPECT_EQ(curvature(p, 5), 100.0f);
  p[5] = Vec3f{5.0f, 0.5f, -0.25f};  // (0, -5, 2.5): 25 + 6.25
  EXPECT_EQ(curvature(p, 5), 31.25f);
  for (int j = 0; j <= 10; ++j) p[j] = Vec3f{float(j * j), 0.0f, 0.0f};
  EXPECT_EQ(curvature(p, 5), 12100.0f);  // (385 - 25) - 250 = 110, squared: not normalised
  EXPECT_THROW(curvature(p, 4), InputError);
  EXPECT_THROW(curvature(p, 6), InputError);
}

TEST(Extraction, FlatWallGivesFlatsAndNoEdges) {
  std::vector<Vec3f> wall;  // the plane x = 10, every 0.2 deg from -30 to +30 deg
  for (int k = 0; k <= 300; ++k) wall.push_back(Vec3f{10.0f, 10.0f * std::tan((-30.0f + 0.2f * float(k)) * kDeg), 0.0f});
  const ScanLines lines = lines_of({wall});
  ExtractionParams p;  // loam_velodyne
  p.less_flat_leaf = 0.0f;
  ExtractionReport report;
  const FeatureSet f = extract_features(lines, p, &report);
  EXPECT_TRUE(f.sharp.empty());
  EXPECT_TRUE(f.less_sharp.empty());
  EXPECT_EQ(f.flat.size(), 24u);  // 4 in each of 6 regions
  EXPECT_EQ(report.masked, 0u);
  // Less-flat: every region point, i.e. [5, 294] (the last region ends one before E = 295).
  EXPECT_EQ(indices(lines, f.less_flat), range_set(5, 294));
  EXPECT_EQ(report.ring_flat[0], 24u);
  EXPECT_EQ(report.ring_less_flat[0], 290u);
}

TEST(Extraction, CornerGivesEdgesAtTheCorner) {
  std::vector<Vec3f> room;  // the walls x = 8 and y = 8 meet at (8, 8), seen at 45 deg (sample 175)
  for (int k = 0; k <= 325; ++k) {
    const float t = (10.0f + 0.2f * float(k)) * kDeg;
    room.push_back(k <= 175 ? Vec3f{8.0f, 8.0f * std::tan(t), 0.0f} : Vec3f{8.0f / std::tan(t), 8.0f, 0.0f});
  }
  const ScanLines lines = lines_of({room});
  const FeatureSet f = extract_features(lines, ExtractionParams{});
  ASSERT_EQ(f.sharp.size(), 1u);
  EXPECT_EQ(indices(lines, f.sharp), (std::set<std::size_t>{175}));
  EXPECT_EQ(indices(lines, f.less_sharp), (std::set<std::size_t>{175}));
  EXPECT_EQ(f.flat.size(), 24u);
  for (const Vec3f& q : f.flat.points) EXPECT_GT(std::hypot(q.x - 8.0f, q.y - 8.0f), 0.25f);
}

// A near object (5 m) in front of a far wall (10 m), both round the sensor, 0.2 deg apart. With no quota and no
// suppression every unmasked region point becomes a flat, so the region points left out are exactly B.3's mask.
class Occlusion : public ::testing::Test {
 protected:
  static ScanLines scene(std::size_t near_lo, std::size_t near_hi) {
    std::vector<Vec3f> ring;
    for (std::size_t k = 0; k < 100; ++k) {
      const float r = k >= near_lo && k <= near_hi ? 5.0f : 10.0f, t = -0.2f * float(k) * kDeg;
      ring.push_back(Vec3f{r * std::cos(t), r * std::sin(t), 0.0f});
    }
    return lines_of({ring});
  }
  static std::set<std::size_t> masked(const ScanLines& lines, const ExtractionParams& base, std::size_t* count) {
    ExtractionParams p = base;
    p.threshold = kInf;
    p.flat = 1000;
    p.suppression_span = 0;
    ExtractionReport report;
    const std::set<std::size_t> flats = indices(lines, extract_features(lines, p, &report).flat);
    std::set<std::size_t> out;
    for (const std::size_t i : range_set(5, 93))  // the region points of a 100-point ring
      if (!flats.count(i)) out.insert(i);
    *count = report.masked;
    return out;
  }
};

TEST_F(Occlusion, MasksTheFarSideOfEachEdge) {
  std::size_t count = 0;
  // Far 39 -> near 40: the 6 far points 34..39. Near 59 -> far 60: the 6 far points 60..65.
  std::set<std::size_t> want = range_set(34, 39);
  for (const std::size_t i : range_set(60, 65)) want.insert(i);
  EXPECT_EQ(masked(scene(40, 59), ExtractionParams{}, &count), want);
  EXPECT_EQ(count, 12u);
}

TEST_F(Occlusion, ParallelTestStillRunsAfterTheSecondBranch) {
  std::size_t count = 0;
  // A one-point object at 50: 49 masks 44..49 (and skips test 2); 50 masks 51..56 and then test 2 masks 50
  // itself, both of its gaps being long: 13 points. ([LIO] would skip test 2 there and leave 50.)
  EXPECT_EQ(masked(scene(50, 50), ExtractionParams{}, &count), range_set(44, 56));
  EXPECT_EQ(count, 13u);
  ExtractionParams parallel_only;
  parallel_only.reject_occluded = false;
  EXPECT_EQ(masked(scene(50, 50), parallel_only, &count), (std::set<std::size_t>{50}));
  EXPECT_EQ(count, 1u);
  EXPECT_TRUE(masked(scene(50, 50), no_rejection(), &count).empty());
  EXPECT_EQ(count, 0u);
  // lio-mapping skips test 2 after that branch too: 50 stays.
  ExtractionParams lio;
  lio.parallel_after_far_mask = false;
  std::set<std::size_t> want = range_set(44, 49);
  for (const std::size_t i : range_set(51, 56)) want.insert(i);
  EXPECT_EQ(masked(scene(50, 50), lio, &count), want);
  EXPECT_EQ(count, 12u);
}

// A rough circle (radius 10 m, +-5 cm radial noise, 1800 points): plenty of candidates above and below 0.1.
std::vector<Vec3f> rough_circle(std::size_t n) {
  std::vector<Vec3f> ring;
  uint32_t state = 12345u;
  for (std::size_t k = 0; k < n; ++k) {
    state = state * 1664525u + 1013904223u;
    const float noise = (float(state >> 8) / float(1u << 24) * 2.0f - 1.0f) * 0.05f;
    const float t = -2.0f * float(M_PI) * float(k) / float(n), r = 10.0f + noise;
    ring.push_back(Vec3f{r * std::cos(t), r * std::sin(t), -1.0f});
  }
  return ring;
}

TEST(Extraction, QuotasPerRegionAndNeighbourSuppression) {
  const ScanLines lines = lines_of({rough_circle(1800)});
  const ExtractionParams p = no_rejection();
  const FeatureSet f = extract_features(lines, p);
  const std::set<std::size_t> sharp = indices(lines, f.sharp), less_sharp = indices(lines, f.less_sharp),
                              flat = indices(lines, f.flat);
  EXPECT_TRUE(std::includes(less_sharp.begin(), less_sharp.end(), sharp.begin(), sharp.end()));
  // Regions of the 1800-point ring: S = 5, E = 1794, sp_j = 5 + 1789 j / 6.
  bool filled = false;
  for (std::size_t j = 0; j < 6; ++j) {
    const std::size_t sp = 5 + 1789 * j / 6, ep = 5 + 1789 * (j + 1) / 6 - 1;
    auto in = [&](const std::set<std::size_t>& s) {
      return std::size_t(std::count_if(s.begin(), s.end(), [&](std::size_t i) { return i >= sp && i <= ep; }));
    };
    EXPECT_LE(in(sharp), 2u) << j;
    EXPECT_LE(in(less_sharp), 20u) << j;
    EXPECT_LE(in(flat), 4u) << j;
    filled = filled || (in(sharp) == 2 && in(less_sharp) == 20 && in(flat) == 4);
  }
  EXPECT_TRUE(filled) << "no region reached its quotas: the test would not see a broken cap";
  // Every gap of this ring is below 0.05 m^2, so each pick masks 5 points each side: no two picks within 5.
  std::set<std::size_t> picks = less_sharp;
  picks.insert(flat.begin(), flat.end());
  ASSERT_EQ(picks.size(), less_sharp.size() + flat.size());
  for (auto it = picks.begin(); std::next(it) != picks.end(); ++it) EXPECT_GT(*std::next(it) - *it, 5u) << *it;
}

// B.2's selection written out plainly for one region over the whole usable span [5, n-6]: every eligible point
// sorted by (curvature, index), edges taken from the top and flats from the bottom, each pick suppressing its
// neighbours. The extractor must pick the same points in the same order, also where its quotas reach past the
// candidates it ranks in one pass and it continues from a heap (large quotas, a rough ring full of edges).
void expect_the_plain_selection(const std::vector<Vec3f>& ring, int less_sharp, int flat) {
  const ScanLines lines = lines_of({ring});
  ExtractionParams p = no_rejection();
  p.regions = 1;
  p.sharp = 2;
  p.less_sharp = less_sharp;
  p.flat = flat;
  const std::size_t n = ring.size(), S = 5, E = n - 6;
  std::vector<float> c(n, 0.0f);
  for (std::size_t i = S; i <= E; ++i) c[i] = curvature(ring, i);
  std::vector<uint8_t> picked(n, 0);
  auto suppress = [&](std::size_t i) {
    picked[i] = 1;
    for (std::size_t l = 1; l <= std::size_t(p.suppression_span) && i + l < n; ++l) {
      if (squared_norm(ring[i + l] - ring[i + l - 1]) > p.suppression_gap_sq) break;
      picked[i + l] = 1;
    }
    for (std::size_t l = 1; l <= std::size_t(p.suppression_span) && i >= l; ++l) {
      if (squared_norm(ring[i - l] - ring[i - l + 1]) > p.suppression_gap_sq) break;
      picked[i - l] = 1;
    }
  };
  std::vector<std::pair<float, std::size_t>> order;
  for (std::size_t i = S; i < E; ++i) order.push_back({c[i], i});  // the region [sp, ep) of one region
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> edges, flats;
  for (auto it = order.rbegin(); it != order.rend() && int(edges.size()) < less_sharp; ++it) {
    if (picked[it->second] || !(it->first > p.threshold)) continue;
    edges.push_back(it->second);
    suppress(it->second);
  }
  for (auto it = order.begin(); it != order.end() && int(flats.size()) < flat; ++it) {
    if (picked[it->second] || !(it->first < p.threshold)) continue;
    flats.push_back(it->second);
    suppress(it->second);
  }
  const FeatureSet f = extract_features(lines, p);
  auto in_order = [&](const FeatureCloud& cloud) {
    std::vector<std::size_t> out;
    for (const Vec3f& q : cloud.points) out.push_back(*indices(lines, FeatureCloud{{q}, {0.0f}, {0.0f}}).begin());
    return out;
  };
  EXPECT_EQ(in_order(f.less_sharp), edges);
  EXPECT_EQ(in_order(f.flat), flats);
  EXPECT_GT(edges.size(), 32u) << "the edges never got past the one-pass ranking";
}

TEST(Extraction, SelectionEqualsAFullSortOfTheRegion) {
  expect_the_plain_selection(rough_circle(1800), 200, 100);
  expect_the_plain_selection(rough_circle(1200), 60, 4);
}

TEST(Extraction, SuppressionWalkStopsAtTheFirstLongGap) {
  // A straight line with a step between points 19 and 20: 19 and 20 have the largest curvature (25 J^2).
  auto stepped = [](float jump) {
    std::vector<Vec3f> ring;
    for (int i = 0; i < 40; ++i) ring.push_back(Vec3f{0.05f * float(i) + (i >= 20 ? jump : 0.0f), 5.0f, 0.0f});
    return lines_of({ring});
  };
  ExtractionParams p = no_rejection();
  p.regions = 1;
  p.sharp = 1;
  p.less_sharp = 3;
  p.flat = 0;
  // 1 m step: the gap (1.05 m)^2 stops the walk at once, so the first pick leaves its neighbour across the
  // step free and both become edges; every other candidate within 5 is masked.
  ScanLines lines = stepped(1.0f);
  EXPECT_EQ(indices(lines, extract_features(lines, p).less_sharp), (std::set<std::size_t>{19, 20}));
  // 10 cm step: (0.15 m)^2 < 0.05, the walk crosses it and masks the neighbour: one edge.
  lines = stepped(0.1f);
  const std::set<std::size_t> one = indices(lines, extract_features(lines, p).less_sharp);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(*one.begin() == 19 || *one.begin() == 20);
}

// B.2's bounds on one ring of 50 points that starts at index 7 (ring 0 has 7 points, too few to use): S = 12,
// E = 51. Curvature grows along the ring, so a region's flat is its first point and its edge its last.
TEST(Extraction, RegionBoundsOfTheThreeSplits) {
  std::vector<Vec3f> short_ring;
  for (int i = 0; i < 7; ++i) short_ring.push_back(Vec3f{float(i), -3.0f, 0.0f});
  const ScanLines lines = lines_of({short_ring, cubic(50, 1e-4, -1.0)});
  ExtractionParams firsts = no_rejection(), lasts = no_rejection();
  firsts.threshold = kInf;  // no edges; the smallest curvature of each region is its flat
  firsts.flat = 1;
  lasts.threshold = -1.0f;  // every point is an edge candidate; the largest of each region is its edge
  lasts.sharp = lasts.less_sharp = 1;
  lasts.flat = 0;
  firsts.suppression_span = lasts.suppression_span = 0;

  // loam_velodyne: sp = (S (6-j) + E j) / 6, ep = (S (5-j) + E (j+1)) / 6 - 1; A-LOAM: sp = S + (E-S) j / 6,
  // ep = S + (E-S)(j+1)/6 - 1. As S is an integer the two agree: [12,17] [18,24] [25,30] [31,37] [38,43] [44,50].
  for (const RegionSplit split : {RegionSplit::kLoam, RegionSplit::kAloam}) {
    firsts.split = lasts.split = split;
    EXPECT_EQ(indices(lines, extract_features(lines, firsts).flat), (std::set<std::size_t>{12, 18, 25, 31, 38, 44}));
    EXPECT_EQ(indices(lines, extract_features(lines, lasts).sharp), (std::set<std::size_t>{17, 24, 30, 37, 43, 50}));
  }

  // F-LOAM: T = 40, L = 6, sectors [5 + 6j, 5 + 6(j+1) - 1] of the ring, the last ending at 5 + 40 - 1 = 44, each
  // copied without its end element: [12,16] [18,22] [24,28] [30,34] [36,40] [42,50] in the cloud.
  ExtractionParams fl = no_rejection();
  fl.split = RegionSplit::kFloam;
  fl.surfaces_are_the_rest = true;
  fl.suppression_span = 0;
  fl.threshold = kInf;  // no edges: the surfaces are the sectors
  const std::set<std::size_t> sectors = {12, 13, 14, 15, 16, 18, 19, 20, 21, 22, 24, 25, 26, 27, 28,
                                         30, 31, 32, 33, 34, 36, 37, 38, 39, 40, 42, 43, 44, 45, 46, 47, 48, 49, 50};
  FeatureSet f = extract_features(lines, fl);
  EXPECT_EQ(indices(lines, f.flat), sectors);
  EXPECT_TRUE(f.sharp.empty());
  // One edge per sector, its last point. F-LOAM marks the next candidate picked before it finds the quota full,
  // so that point is not a surface either.
  fl.threshold = -1.0f;
  fl.less_sharp = 1;
  f = extract_features(lines, fl);
  EXPECT_EQ(indices(lines, f.sharp), (std::set<std::size_t>{16, 22, 28, 34, 40, 50}));
  EXPECT_EQ(indices(lines, f.less_sharp), indices(lines, f.sharp));
  std::set<std::size_t> surfaces = sectors;
  for (const std::size_t i : {16, 22, 28, 34, 40, 50, 15, 21, 27, 33, 39, 49}) surfaces.erase(i);
  EXPECT_EQ(indices(lines, f.flat), surfaces);
  EXPECT_EQ(indices(lines, f.less_flat), surfaces);
}

// A 17-point ring has E - S = 6: six one-point regions. loam_velodyne skips regions with ep <= sp; A-LOAM
// keeps them (its ring test is E - S < 6). The 11-point ring before it is too short for either.
TEST(Extraction, ShortRingsAndOnePointRegions) {
  std::vector<Vec3f> eleven, seventeen;
  for (int i = 0; i < 11; ++i) eleven.push_back(Vec3f{float(i), 3.0f, 0.0f});
  for (int i = 0; i < 17; ++i) seventeen.push_back(Vec3f{0.05f * float(i), 5.0f, 0.0f});
  const ScanLines lines = lines_of({eleven, seventeen});
  ExtractionParams p = no_rejection();
  p.threshold = kInf;
  p.suppression_span = 0;
  EXPECT_TRUE(extract_features(lines, p).flat.empty());
  p.split = RegionSplit::kAloam;
  EXPECT_EQ(indices(lines, extract_features(lines, p).flat), range_set(16, 21));
}

// NOTE B.2: with flat = 1 each region's only flat is the one taken last. The curve's curvature is smallest at
// i0 = 33.4, between regions 2 = [24, 33] and 3 = [34, 43] of the 70-point ring (S = 5, E = 64).
TEST(Extraction, AloamFlatBreakLeavesTheLastFlatsNeighboursFree) {
  const ScanLines lines = lines_of({cubic(70, 2e-5, 33.4)});
  ExtractionParams p = no_rejection();
  p.flat = 1;
  // loam_velodyne: 33 masks 34..38, so region 3 takes 39, which masks 40..44, so region 4 takes 45.
  EXPECT_EQ(indices(lines, extract_features(lines, p).flat), (std::set<std::size_t>{13, 23, 33, 39, 45, 54}));
  // A-LOAM breaks before masking: every region takes its own minimum.
  p.flat_break_before_mask = true;
  EXPECT_EQ(indices(lines, extract_features(lines, p).flat), (std::set<std::size_t>{13, 23, 33, 34, 44, 54}));
}

TEST(Extraction, FloamEdgesAndSurfaces) {
  const ScanLines lines = lines_of({rough_circle(1800), rough_circle(130)});
  ExtractionParams p = no_rejection();
  p.split = RegionSplit::kFloam;
  p.surfaces_are_the_rest = true;
  p.min_ring_points = 131;
  ExtractionReport report;
  const FeatureSet f = extract_features(lines, p, &report);
  EXPECT_EQ(report.ring_less_sharp[1] + report.ring_flat[1], 0u);  // 130 points: too few
  EXPECT_GT(f.sharp.size(), 60u);
  EXPECT_LE(f.sharp.size(), 120u);  // at most 20 in each of 6 sectors
  EXPECT_EQ(indices(lines, f.sharp), indices(lines, f.less_sharp));
  EXPECT_EQ(indices(lines, f.flat), indices(lines, f.less_flat));
  // Edges are above the threshold; surfaces are the rest, whatever their curvature.
  for (const std::size_t i : indices(lines, f.sharp)) EXPECT_GT(curvature(lines.points, i), 0.1f);
  std::size_t curved_surfaces = 0;
  for (const std::size_t i : indices(lines, f.flat)) curved_surfaces += curvature(lines.points, i) > 0.1f;
  EXPECT_GT(curved_surfaces, 0u);
  // Each edge takes itself and at most 10 neighbours out of the surfaces, the 21st candidate one more.
  const std::size_t sector_points = 1790 - 6;  // T = 1790 values, minus the 6 sector ends
  EXPECT_LE(f.flat.size() + f.sharp.size(), sector_points);
  EXPECT_GE(f.flat.size() + 11 * f.sharp.size() + 6, sector_points);
}

// B.4: centroids per 0.2 m cell of the global grid, cells in (z, y, x) order, ring and time averaged too.
TEST(Extraction, LessFlatVoxelGridPerRing) {
  std::vector<Vec3f> wall;
  for (int k = 0; k <= 300; ++k) wall.push_back(Vec3f{10.0f, -3.0f + 0.02f * float(k), 0.05f * float(k % 7)});
  ScanLines lines = lines_of({wall, wall});
  for (std::size_t i = 0; i < lines.size(); ++i) lines.s[i] = float(i % 10) / 10.0f;
  ExtractionParams p = no_rejection();
  const FeatureSet all = extract_features(lines, p);
  p.less_flat_leaf = 0.2f;
  ExtractionReport report;
  const FeatureSet grid = extract_features(lines, p, &report);

  // The same grid computed here, ring by ring.
  struct Sum {
    double x = 0, y = 0, z = 0, ring = 0, s = 0;
    int n = 0;
  };
  std::vector<std::tuple<float, float, float, float, float>> want;
  std::size_t k = 0;
  for (std::size_t ring = 0; ring < 2; ++ring) {
    std::map<std::tuple<int, int, int>, Sum> cells;
    for (; k < all.less_flat.size() && all.less_flat.ring[k] == float(ring); ++k) {
      const Vec3f& q = all.less_flat.points[k];
      const float inv = 1.0f / 0.2f;  // PCL's VoxelGrid: floor(p * inverse leaf)
      Sum& c = cells[{int(std::floor(q.z * inv)), int(std::floor(q.y * inv)), int(std::floor(q.x * inv))}];
      c.x += q.x, c.y += q.y, c.z += q.z, c.ring += all.less_flat.ring[k], c.s += all.less_flat.s[k], ++c.n;
    }
    EXPECT_EQ(report.ring_less_flat[ring], cells.size());
    for (const auto& [key, c] : cells)
      want.emplace_back(float(c.x / c.n), float(c.y / c.n), float(c.z / c.n), float(c.ring / c.n), float(c.s / c.n));
  }
  ASSERT_EQ(grid.less_flat.size(), want.size());
  ASSERT_LT(want.size(), all.less_flat.size() / 3);
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(grid.less_flat.points[i].x, std::get<0>(want[i]), 1e-5f) << i;
    EXPECT_NEAR(grid.less_flat.points[i].y, std::get<1>(want[i]), 1e-5f) << i;
    EXPECT_NEAR(grid.less_flat.points[i].z, std::get<2>(want[i]), 1e-5f) << i;
    EXPECT_NEAR(grid.less_flat.ring[i], std::get<3>(want[i]), 1e-6f) << i;
    EXPECT_NEAR(grid.less_flat.s[i], std::get<4>(want[i]), 1e-6f) << i;
  }
  EXPECT_EQ(grid.flat.size(), all.flat.size());  // flats are never downsampled
}

TEST(Extraction, RejectsBrokenInput) {
  ScanLines lines = lines_of({rough_circle(100)});
  ExtractionParams p;
  p.regions = 0;
  EXPECT_THROW(extract_features(lines, p), InputError);
  lines.end[0] = 101;
  EXPECT_THROW(extract_features(lines, ExtractionParams{}), InputError);
  lines.end[0] = 100;
  lines.s.pop_back();
  EXPECT_THROW(extract_features(lines, ExtractionParams{}), InputError);
}

}  // namespace
}  // namespace canyon::features
