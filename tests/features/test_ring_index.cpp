// RingIndex against brute force: the nearest point of the cloud (the least distance, then the lowest index)
// and the nearest point of one ring, on scan-like clouds of cones about the sensor and on clouds that test
// its bounds: duplicated points (ties), points on the sensor's axis and at its origin, rings out of order,
// queries on the axis, behind the sensor and beyond the gate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/features/ring_index.hpp"
#include "core/math/distance.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

struct Found {
  uint32_t index = kNone;
  float d = 0.0f;
};

// The least (squared distance, index) within the gate, over the points `use` admits.
template <typename Use>
Found brute_force(const FeatureCloud& c, Vec3f q, float gate, const Use& use) {
  Found best;
  best.d = gate;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!use(k)) continue;
    const float d = squared_distance(c.points[k], q);
    if (d < best.d || (d == best.d && best.index == kNone)) best = {uint32_t(k), d};
  }
  return best;
}

// `rings` cones of points at ranges that jump (walls and gaps), ring by ring or shuffled, with every tenth
// point a copy of an earlier one on its ring (exact ties). Cone r is numbered (r * label_step) % rings (a
// step coprime to `rings` numbers them out of elevation order, as some drivers' laser ids are); its points
// scatter by up to `elevation_jitter` rad (a quarter of the spacing or more: neighbouring bands overlap).
FeatureCloud scan_like(int rings, int per_ring, bool shuffled, unsigned seed, int label_step = 1,
                       float elevation_jitter = 0.003f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> range(2.0f, 40.0f), jitter(-0.003f, 0.003f),
      elevation_scatter(-elevation_jitter, elevation_jitter);
  FeatureCloud c;
  for (int r = 0; r < rings; ++r) {
    const float elevation = (-25.0f + 1.33f * float(r)) * float(M_PI) / 180.0f;
    float rho = range(rng);
    for (int i = 0; i < per_ring; ++i) {
      if (i % 37 == 0) rho = range(rng);
      const float a = 2.0f * float(M_PI) * float(i) / float(per_ring) + jitter(rng);
      const float e = elevation + elevation_scatter(rng);
      Vec3f p{rho * std::cos(e) * std::cos(a), rho * std::cos(e) * std::sin(a), rho * std::sin(e)};
      if (i % 10 == 9) p = c.points[c.size() - 5];
      c.points.push_back(p);
      c.ring.push_back(float(r * label_step % rings) + float(i) / float(per_ring));
      c.s.push_back(0.0f);
    }
  }
  if (shuffled) {
    std::vector<std::size_t> order(c.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), rng);
    FeatureCloud s;
    for (std::size_t k : order) {
      s.points.push_back(c.points[k]);
      s.ring.push_back(c.ring[k]);
      s.s.push_back(c.s[k]);
    }
    return s;
  }
  return c;
}

std::vector<Vec3f> queries_near(const FeatureCloud& c, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> offset(0.0f, 0.3f);
  std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
  std::vector<Vec3f> out;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f p = c.points[pick(rng)];
    out.push_back(Vec3f{p.x + offset(rng), p.y + offset(rng), p.z + offset(rng)});
  }
  for (const Vec3f& p : {c.points[0], c.points[c.size() / 2]}) out.push_back(p);  // on a point: distance 0
  out.push_back(Vec3f{0.0f, 0.0f, 3.0f});    // on the axis
  out.push_back(Vec3f{0.0f, 0.0f, 0.0f});    // at the origin
  out.push_back(Vec3f{-80.0f, 5.0f, 20.0f});  // beyond every gate
  return out;
}

struct OnRing {
  Found best;
  float bound() const { return best.d; }
  void offer(uint32_t k, float d) {
    if (d < best.d || (d == best.d && k < best.index)) best = {k, d};
  }
};

void expect_brute_force_answers(const FeatureCloud& c, int rings) {
  const RingIndex index(c, 2);
  for (const float gate : {0.05f, 1.0f, 25.0f}) {
    std::size_t found = 0;
    for (const Vec3f& q : queries_near(c, 7)) {
      const Found want = brute_force(c, q, gate, [](std::size_t) { return true; });
      uint32_t k = kNone;
      float d = -1.0f;
      const bool hit = index.nearest(RingIndex::probe(q), gate, k, d);
      ASSERT_EQ(hit, want.index != kNone) << q.x << " " << q.y << " " << q.z;
      if (!hit) continue;
      ++found;
      EXPECT_EQ(k, want.index) << q.x << " " << q.y << " " << q.z;
      EXPECT_EQ(d, want.d);
      // The nearest on one ring, as ScanMatcher's partner searches ask.
      const int ring = int(c.ring[want.index]);
      for (const int r : {ring - 1, ring, ring + 1}) {
        const Found on_ring = brute_force(c, q, gate, [&](std::size_t i) { return int(c.ring[i]) == r; });
        OnRing v{{kNone, gate}};
        index.search(r, RingIndex::probe(q), v);
        EXPECT_EQ(v.best.index, on_ring.index) << "ring " << r;
      }
    }
    if (gate >= 1.0f) EXPECT_GT(found, 1000u);
  }
  OnRing none{{kNone, 25.0f}};
  index.search(rings + 5, RingIndex::probe(c.points[0]), none);  // a ring the cloud does not have
  EXPECT_EQ(none.best.index, kNone);
}

TEST(RingIndex, NearestOnScanLikeRingsIsTheBruteForceOne) {
  expect_brute_force_answers(scan_like(12, 600, false, 1), 12);
}

TEST(RingIndex, RingsOutOfOrderGiveTheSameAnswers) {
  expect_brute_force_answers(scan_like(8, 400, true, 2), 8);
}

// The search that climbs from q's band stops at the first band beyond its best; rings numbered out of
// elevation order take the search that bounds every band.
TEST(RingIndex, RingsNumberedOutOfElevationOrderGiveTheSameAnswers) {
  expect_brute_force_answers(scan_like(12, 600, false, 5, 5), 12);
}

// Ring numbers thousands apart: found by a search over the rings, not the table of numbers.
TEST(RingIndex, RingNumbersFarApartGiveTheSameAnswers) {
  FeatureCloud c = scan_like(6, 500, false, 8);
  for (float& r : c.ring) r = std::floor(r) * 1500.0f + (r - std::floor(r));
  const RingIndex index(c, 2);
  for (const Vec3f& q : queries_near(c, 9)) {
    const Found want = brute_force(c, q, 1.0f, [](std::size_t) { return true; });
    uint32_t k = kNone;
    float d = -1.0f;
    ASSERT_EQ(index.nearest(RingIndex::probe(q), 1.0f, k, d), want.index != kNone);
    if (want.index == kNone) continue;
    EXPECT_EQ(k, want.index);
    const int ring = int(c.ring[want.index]);
    const Found on_ring = brute_force(c, q, 1.0f, [&](std::size_t i) { return int(c.ring[i]) == ring; });
    OnRing v{{kNone, 1.0f}};
    index.search(ring, RingIndex::probe(q), v);
    EXPECT_EQ(v.best.index, on_ring.index);
    OnRing none{{kNone, 1.0f}};
    index.search(ring + 1, RingIndex::probe(q), none);
    EXPECT_EQ(none.best.index, kNone);
  }
}

TEST(RingIndex, OverlappingBandsGiveTheSameAnswers) {
  expect_brute_force_answers(scan_like(12, 600, false, 6, 1, 0.015f), 12);
  expect_brute_force_answers(scan_like(12, 600, true, 7, 1, 0.04f), 12);
}

TEST(RingIndex, PointsOnTheAxisAndAtTheOriginAreFound) {
  FeatureCloud c = scan_like(4, 300, false, 3);
  for (const Vec3f& p : {Vec3f{0, 0, 2.5f}, Vec3f{0, 0, -1.0f}, Vec3f{0, 0, 0}}) {
    c.points.push_back(p);
    c.ring.push_back(2.0f);
    c.s.push_back(0.0f);
  }
  expect_brute_force_answers(c, 4);
  const RingIndex index(c, 1);
  uint32_t k;
  float d;
  ASSERT_TRUE(index.nearest(RingIndex::probe(Vec3f{0.01f, 0.0f, 2.4f}), 1.0f, k, d));
  EXPECT_EQ(c.points[k].z, 2.5f);
  ASSERT_TRUE(index.nearest(RingIndex::probe(Vec3f{0.0f, 0.02f, 0.01f}), 1.0f, k, d));
  EXPECT_EQ(c.points[k].z, 0.0f);
}

TEST(RingIndex, EmptyCloudAndNonFinitePoints) {
  const RingIndex empty(FeatureCloud{}, 2);
  uint32_t k;
  float d;
  EXPECT_FALSE(empty.nearest(RingIndex::probe(Vec3f{1, 2, 3}), 25.0f, k, d));
  FeatureCloud c = scan_like(2, 50, false, 4);
  c.points[17].y = std::numeric_limits<float>::quiet_NaN();
  try {
    const RingIndex bad(c, 2);
    FAIL() << "no error for a NaN point";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 17"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace canyon::features
