// B.4's less-flat grid (LeafGrid) against a plain reference written here: leaves floor(p / leaf) in PCL
// VoxelGrid's order (z, then y, then x), each the centroid of its points summed run by run in input order.
// Both of LeafGrid's sorts are covered: one integer per run where a ring's leaves and runs fit in 64 bits,
// (leaf, run) pairs where they do not.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "core/features/leaf_grid.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

struct Sum {
  double x = 0, y = 0, z = 0, ring = 0, s = 0;
  std::size_t n = 0;
  void add(const Sum& o) { x += o.x, y += o.y, z += o.z, ring += o.ring, s += o.s, n += o.n; }
};

FeatureCloud reference(const std::vector<Vec3f>& points, const std::vector<float>& rings,
                       const std::vector<float>& times, float leaf) {
  using Key = std::tuple<long, long, long>;  // (z, y, x)
  const float inv = 1.0f / leaf;
  const auto key = [&](const Vec3f& p) {
    return Key{long(std::floor(p.z * inv)), long(std::floor(p.y * inv)), long(std::floor(p.x * inv))};
  };
  std::map<Key, std::vector<Sum>> runs;  // each leaf's runs, in input order
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Key k = key(points[i]);
    if (i == 0 || key(points[i - 1]) != k) runs[k].push_back(Sum{});
    Sum& r = runs[k].back();
    r.add(Sum{points[i].x, points[i].y, points[i].z, rings[i], times[i], 1});
  }
  FeatureCloud out;
  for (const auto& [k, list] : runs) {
    Sum sum;
    for (const Sum& r : list) sum.add(r);
    const double w = 1.0 / double(sum.n);
    out.points.push_back(Vec3f{float(sum.x * w), float(sum.y * w), float(sum.z * w)});
    out.ring.push_back(float(sum.ring * w));
    out.s.push_back(float(sum.s * w));
  }
  return out;
}

// A ring-like sweep whose points hop between two heights (two beams read as one ring), so that runs are
// short and leaves recur out of order, with 2 cm of noise.
void check_against_reference(float radius, float leaf, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  std::vector<Vec3f> points;
  std::vector<float> rings, times;
  for (std::size_t i = 0; i < n; ++i) {
    const float a = 2.0f * float(M_PI) * float(i) / float(n);
    const float z = (i % 3 == 0 ? -1.7f : -1.2f) + noise(rng);
    points.push_back(Vec3f{radius * std::cos(a) + noise(rng), radius * std::sin(a) + noise(rng), z});
    if (i % 4 == 3) points.back() = points[i - 2];  // a leaf seen again after another: however fine the grid
    rings.push_back(7.0f + float(i) / float(n));
    times.push_back(float(i) / float(n));
  }
  LeafGrid grid;
  grid.begin(leaf, "the test ring");
  for (std::size_t i = 0; i < n; ++i) grid.add(points[i], rings[i], times[i]);
  FeatureCloud got;
  grid.emit(got);
  const FeatureCloud want = reference(points, rings, times, leaf);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_LT(got.size(), n);  // some leaves hold several points
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got.points[i].x, want.points[i].x) << i;
    EXPECT_EQ(got.points[i].y, want.points[i].y) << i;
    EXPECT_EQ(got.points[i].z, want.points[i].z) << i;
    EXPECT_EQ(got.ring[i], want.ring[i]) << i;
    EXPECT_EQ(got.s[i], want.s[i]) << i;
  }
}

TEST(LeafGrid, RingOfShortRunsMatchesThePlainGrid) {
  check_against_reference(15.0f, 0.2f, 4000, 1);  // a few hundred leaves a side: one integer per run
}

TEST(LeafGrid, LeavesTooManyToPackMatchThePlainGrid) {
  // 1e-4 m leaves over a 100 m ring: 21 bits an axis, more than 64 with the run: the pair sort.
  check_against_reference(100.0f, 1e-4f, 3000, 2);
}

TEST(LeafGrid, ReusedAcrossRingsAndEmptyRing) {
  LeafGrid grid;
  FeatureCloud out;
  grid.begin(0.2f, "ring 0");
  grid.emit(out);
  EXPECT_TRUE(out.empty());
  grid.add(Vec3f{1.05f, 0.0f, 0.0f}, 0.0f, 0.0f);
  grid.add(Vec3f{1.15f, 0.0f, 0.0f}, 0.0f, 1.0f);
  grid.emit(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(out.points[0].x, 1.1f);
  EXPECT_FLOAT_EQ(out.s[0], 0.5f);
  grid.begin(0.2f, "ring 1");  // the next ring starts clean
  grid.add(Vec3f{-3.0f, 2.0f, 1.0f}, 1.0f, 0.25f);
  grid.emit(out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out.points[1].x, -3.0f);
}

TEST(LeafGrid, PointBeyondTheLeafRangeNamesTheRing) {
  LeafGrid grid;
  grid.begin(1e-4f, "ring 5 of scan.pcd");
  try {
    grid.add(Vec3f{500.0f, 0.0f, 0.0f}, 5.0f, 0.0f);
    FAIL() << "no error for a point 5e6 leaves out";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ring 5 of scan.pcd"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace canyon::features
