// The LOAM-family feature map against plain references: a brute-force search over the window, a PCL
// VoxelGrid-style re-filter of old and new points, and the window rules written out by hand.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "core/mapping/feature_map.hpp"
#include "core/math/voxel_key.hpp"

namespace canyon::mapping {
namespace {

constexpr FeatureClass kCorner = FeatureClass::kCorner;
constexpr FeatureClass kSurface = FeatureClass::kSurface;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

bool same(Vec3f a, Vec3f b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// The squared distance exactly as the map computes it (both files build without fused multiply-adds).
float squared_distance(Vec3f a, Vec3f q) {
  const float dx = a.x - q.x, dy = a.y - q.y, dz = a.z - q.z;
  return dx * dx + dy * dy + dz * dz;
}

// Brute force: every window point closer than the gate, by (squared distance, x, y, z), the first k.
std::vector<std::pair<float, Vec3f>> brute_force(const std::vector<Vec3f>& window, Vec3f q, int k, float gate) {
  std::vector<std::pair<float, Vec3f>> found;
  for (const Vec3f& p : window) {
    const float d2 = squared_distance(p, q);
    if (d2 < gate) found.push_back({d2, p});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::make_tuple(a.first, a.second.x, a.second.y, a.second.z) <
           std::make_tuple(b.first, b.second.x, b.second.y, b.second.z);
  });
  if (int(found.size()) > k) found.resize(k);
  return found;
}

// Checks nearest() against brute_force() for each query; returns how many queries found fewer than k.
int expect_matches_brute_force(const FeatureMap& map, FeatureClass cls, const std::vector<Vec3f>& window,
                               const std::vector<Vec3f>& queries, int k, float gate) {
  int short_counts = 0;
  std::vector<Vec3f> p(k);
  std::vector<float> d2(k);
  for (const Vec3f& q : queries) {
    const auto want = brute_force(window, q, k, gate);
    const int n = map.nearest(cls, q, k, gate, p.data(), d2.data());
    EXPECT_EQ(n, int(want.size())) << "query " << q.x << " " << q.y << " " << q.z;
    if (n != int(want.size())) continue;
    short_counts += n < k;
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(d2[i], want[i].first) << "rank " << i;
      EXPECT_TRUE(same(p[i], want[i].second)) << "rank " << i;
    }
  }
  return short_counts;
}

// A cloud with dense patches, sparse scatter and empty gaps, over several 10 m cubes.
std::vector<Vec3f> mixed_cloud(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<Vec3f> pts;
  for (int i = 0; i < n; ++i) {
    const float x = 18 * u(rng), y = 18 * u(rng);
    if (i % 3 == 0) pts.push_back({x, y, 0.05f * u(rng)});           // ground
    else if (i % 3 == 1) pts.push_back({8 + 0.05f * u(rng), y, 3 + 3 * u(rng)});  // wall
    else if (i % 30 == 2) pts.push_back({x, y, 6 * u(rng)});         // sparse scatter
  }
  return pts;
}

std::vector<Vec3f> queries_near(const std::vector<Vec3f>& cloud, std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<Vec3f> q;
  for (int i = 0; i < n; ++i) {
    const Vec3f& p = cloud[rng() % cloud.size()];
    q.push_back({p.x + 0.8f * u(rng), p.y + 0.8f * u(rng), p.z + 0.8f * u(rng)});
  }
  return q;
}

TEST(FeatureMap, NearestEqualsBruteForceOverCubeWindow) {
  FeatureMapParams params;
  params.cube = 10;  // small cubes, so the window cuts through the cloud
  params.half_extent[0] = 1;
  params.half_extent[1] = 1;
  params.half_extent[2] = 0;
  FeatureMap map(params);
  std::mt19937 rng(7);
  for (int frame = 0; frame < 3; ++frame) {
    map.insert(kCorner, mixed_cloud(rng, 6000), at(0, 0, 0));
    map.insert(kSurface, mixed_cloud(rng, 30000), at(0, 0, 0));
  }
  map.set_window(at(3, -4, 1));  // cube (0, 0, 0): x, y in [-15, 15), z in [-5, 5)
  for (FeatureClass cls : {kCorner, kSurface}) {
    std::vector<Vec3f> window;
    for (const Vec3f& p : map.points(cls)) {
      const auto cube = [](float v) { return int(std::floor((double(v) + 5.0) / 10.0)); };
      if (std::abs(cube(p.x)) <= 1 && std::abs(cube(p.y)) <= 1 && cube(p.z) == 0) window.push_back(p);
    }
    ASSERT_LT(window.size(), map.size(cls));
    EXPECT_EQ(map.window_size(cls), window.size());
    const std::vector<Vec3f> queries = queries_near(map.points(cls), rng, 4000);
    const int short_counts = expect_matches_brute_force(map, cls, window, queries, 5, 1.0f);
    EXPECT_GT(short_counts, 100);  // sparse areas and window edges do give fewer than 5
    expect_matches_brute_force(map, cls, window, queries, 5, 0.3f);
  }
}

// within() lists exactly the window points inside any radius (wider than the cells too), and the k nearest
// among what it gathered around a nearby centre are nearest()'s.
TEST(FeatureMap, WithinGathersTheWindowAndAnswersNearbyQueries) {
  for (const MapWindow kind : {MapWindow::kCubes, MapWindow::kBox}) {
    FeatureMapParams params;
    params.window = kind;
    params.cube = 10;
    params.half_extent[2] = 0;
    params.box_half = 12;
    FeatureMap map(params);
    std::mt19937 rng(11);
    map.insert(kSurface, mixed_cloud(rng, 30000), at(0, 0, 0));
    map.set_window(at(3, -4, 1));
    std::vector<Vec3f> window;
    for (const Vec3f& p : map.points(kSurface)) {
      const auto cube = [](float v) { return int(std::floor((double(v) + 5.0) / 10.0)); };
      const bool in = kind == MapWindow::kBox
                          ? std::abs(p.x - 3.0f) <= 12 && std::abs(p.y + 4.0f) <= 12 && std::abs(p.z - 1.0f) <= 12
                          : std::abs(cube(p.x)) <= 2 && std::abs(cube(p.y)) <= 2 && cube(p.z) == 0;
      if (in) window.push_back(p);
    }
    ASSERT_LT(window.size(), map.size(kSurface));
    const auto order = [](const Vec3f& a, const Vec3f& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
    std::vector<Vec3f> got, p(5);
    std::vector<float> d2(5);
    Vec3f want_p[5];
    float want_d2[5];
    for (const Vec3f& c : queries_near(map.points(kSurface), rng, 300)) {
      for (const float r : {0.5f, 1.1f, 3.0f}) {
        map.within(kSurface, c, r * r, got);
        std::vector<Vec3f> want;
        for (const Vec3f& w : window)
          if (squared_distance(w, c) < r * r) want.push_back(w);
        std::sort(got.begin(), got.end(), order);
        std::sort(want.begin(), want.end(), order);
        ASSERT_EQ(got.size(), want.size()) << "radius " << r;
        for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(same(got[i], want[i])) << "radius " << r;
      }
      map.within(kSurface, c, 1.1f * 1.1f, got);
      for (const Vec3f offset : {Vec3f{0.05f, -0.03f, 0.02f}, Vec3f{-0.07f, 0.0f, 0.07f}}) {
        const Vec3f q{c.x + offset.x, c.y + offset.y, c.z + offset.z};
        const int n = map.nearest(kSurface, q, 5, 1.0f, want_p, want_d2);
        ASSERT_EQ(nearest_among(got, q, 5, 1.0f, p.data(), d2.data()), n);
        for (int i = 0; i < n; ++i) {
          EXPECT_EQ(d2[i], want_d2[i]);
          EXPECT_TRUE(same(p[i], want_p[i]));
        }
      }
    }
  }
}

TEST(FeatureMap, NearestEqualsBruteForceOverBox) {
  FeatureMapParams params;
  params.window = MapWindow::kBox;
  params.box_half = 30;
  FeatureMap map(params);
  std::mt19937 rng(8);
  map.insert(kSurface, mixed_cloud(rng, 40000), at(0, 0, 0));
  map.set_window(at(10, 5, 0));  // the box [-20, 40] x [-25, 35] cuts the cloud at x = -18..-20 only
  map.set_window(at(25, 5, 0));  // [-5, 55] x [-25, 35]
  std::vector<Vec3f> window;
  for (const Vec3f& p : map.points(kSurface))
    if (p.x >= -5 && p.x <= 55) window.push_back(p);
  ASSERT_LT(window.size(), map.size(kSurface));
  EXPECT_EQ(map.window_size(kSurface), window.size());
  expect_matches_brute_force(map, kSurface, window, queries_near(map.points(kSurface), rng, 3000), 5, 1.0f);
}

TEST(FeatureMap, TiesAreBrokenByCoordinates) {
  // A lattice of 0.5 m (one point per 0.2 m leaf, each its own mean): a query at a lattice cell's centre has
  // 8 neighbours at exactly the same distance, of which k = 5 are kept.
  FeatureMapParams params;
  FeatureMap map(params);
  std::vector<Vec3f> lattice;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int l = -4; l <= 4; ++l) lattice.push_back({0.5f * i, 0.5f * j, 0.5f * l});
  map.insert(kCorner, lattice, at(0, 0, 0));
  map.set_window(at(0, 0, 0));
  std::vector<Vec3f> queries;
  for (int i = -5; i <= 4; ++i) queries.push_back({0.25f + 0.5f * i, 0.25f, -0.25f});
  expect_matches_brute_force(map, kCorner, lattice, queries, 5, 1.0f);
  // The gate is strict: of the lattice points around a lattice point, those at exactly 1 m are left out.
  std::vector<Vec3f> all(40);
  std::vector<float> all_d2(40);
  EXPECT_EQ(map.nearest(kCorner, {0, 0, 0}, 40, 1.0f, all.data(), all_d2.data()), 1 + 6 + 12 + 8);
  expect_matches_brute_force(map, kCorner, lattice, {{0, 0, 0}, {0.5f, -1, 0}}, 40, 1.0f);
  Vec3f p[5];
  float d2[5];
  ASSERT_EQ(map.nearest(kCorner, {0.25f, 0.25f, 0.25f}, 5, 1.0f, p, d2), 5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(d2[i], 0.1875f);
  EXPECT_TRUE(same(p[0], {0, 0, 0}) && same(p[1], {0, 0, 0.5f}) && same(p[2], {0, 0.5f, 0}) &&
              same(p[3], {0, 0.5f, 0.5f}) && same(p[4], {0.5f, 0, 0}));
}

TEST(FeatureMap, GateWiderThanRadiusThrows) {
  FeatureMapParams params;
  params.radius = 1.0f;
  FeatureMap map(params);
  Vec3f p[5];
  float d2[5];
  EXPECT_THROW(map.nearest(kSurface, {0, 0, 0}, 5, 1.01f, p, d2), std::invalid_argument);
  EXPECT_NO_THROW(map.nearest(kSurface, {0, 0, 0}, 5, 1.0f, p, d2));
}

// PCL's VoxelGrid by hand: leaf (floor(p * (1/leaf)) per axis) -> mean, in leaf order (x, then y, then z).
using Reference = std::map<std::tuple<int, int, int>, Eigen::Vector3d>;
Reference voxel_grid(const std::vector<Vec3f>& pts, float leaf) {
  std::map<std::tuple<int, int, int>, std::pair<Eigen::Vector3d, int>> sums;
  const float inv = 1.0f / leaf;
  for (const Vec3f& p : pts) {
    const std::tuple<int, int, int> key{int(std::floor(p.x * inv)), int(std::floor(p.y * inv)),
                                        int(std::floor(p.z * inv))};
    auto& s = sums.try_emplace(key, Eigen::Vector3d::Zero(), 0).first->second;
    s.first += Eigen::Vector3d(p.x, p.y, p.z);
    ++s.second;
  }
  Reference out;
  for (const auto& [key, s] : sums) out[key] = s.first / s.second;
  return out;
}

std::vector<Vec3f> as_points(const Reference& r) {
  std::vector<Vec3f> out;
  for (const auto& kv : r) out.push_back({float(kv.second.x()), float(kv.second.y()), float(kv.second.z())});
  return out;
}

void expect_near(const std::vector<Vec3f>& got, const std::vector<Vec3f>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, want[i].x, 1e-5f) << i;
    EXPECT_NEAR(got[i].y, want[i].y, 1e-5f) << i;
    EXPECT_NEAR(got[i].z, want[i].z, 1e-5f) << i;
  }
}

TEST(FeatureMap, LeafIsMeanOfOldPointAndNewPoints) {
  FeatureMapParams params;  // corner leaf 0.2, surface leaf 0.4
  FeatureMap map(params);
  // By hand: x = 0.02 and 0.06 share both a 0.2 and a 0.4 leaf; x = 0.10 and 0.13 too; x = 0.3 only the 0.4 one.
  const std::vector<Vec3f> first = {{0.02f, 0.1f, 0.1f}, {0.06f, 0.1f, 0.1f}};
  const std::vector<Vec3f> second = {{0.10f, 0.1f, 0.1f}, {0.13f, 0.1f, 0.1f}, {0.30f, 0.1f, 0.1f}};
  for (FeatureClass cls : {kCorner, kSurface}) {
    map.insert(cls, first, at(0, 0, 0));
    map.insert(cls, second, at(0, 0, 0));
  }
  // Corners: leaf [0, 0.2) holds (0.04 + 0.10 + 0.13) / 3 = 0.09 (not 0.0775, the mean of all four), leaf
  // [0.2, 0.4) holds 0.3. Surfaces: one leaf, (0.04 + 0.10 + 0.13 + 0.30) / 4 = 0.1425.
  expect_near(map.points(kCorner), {{0.09f, 0.1f, 0.1f}, {0.30f, 0.1f, 0.1f}});
  expect_near(map.points(kSurface), {{0.1425f, 0.1f, 0.1f}});

  // Random frames against the re-filter of old map and new points, per class at its own leaf.
  FeatureMap big(params);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-3, 3);
  Reference ref[2];
  for (int frame = 0; frame < 4; ++frame) {
    std::vector<Vec3f> pts(5000);
    for (Vec3f& p : pts) p = {u(rng), u(rng), 0.3f * u(rng)};
    for (FeatureClass cls : {kCorner, kSurface}) {
      big.insert(cls, pts, at(0, 0, 0));
      std::vector<Vec3f> old_and_new = as_points(ref[int(cls)]);
      old_and_new.insert(old_and_new.end(), pts.begin(), pts.end());
      ref[int(cls)] = voxel_grid(old_and_new, cls == kCorner ? 0.2f : 0.4f);
      expect_near(big.points(cls), as_points(ref[int(cls)]));
      EXPECT_EQ(big.size(cls), ref[int(cls)].size());
    }
  }
}

// The map finds a leaf's point through the leaf's cell, which holds only because a mean of floats that share
// a leaf stays in it. Points on and beside leaf faces (the float each side of k * leaf, where the float
// product with 1/leaf decides), on both sides of zero and far out, inserted again and again.
TEST(FeatureMap, MeansStayInTheLeafOfTheirPoints) {
  FeatureMapParams params;
  FeatureMap map(params);
  std::mt19937 rng(7);
  std::vector<Vec3f> pts;
  for (float base : {0.0f, 0.2f, -0.2f, 1.0f, -3.4f, 97.6f, -1000.2f}) {
    for (int step = -3; step <= 3; ++step) {
      float v = base;
      for (int s = 0; s < std::abs(step); ++s) v = std::nextafter(v, step < 0 ? -1e9f : 1e9f);
      pts.push_back({v, 0.1f, 0.1f});
      pts.push_back({0.1f, v, -v});
      pts.push_back({v, v, v});
    }
  }
  std::set<uint64_t> leaves[2];
  const float leaf[2] = {params.corner_leaf, params.surface_leaf};
  for (int round = 0; round < 6; ++round) {
    std::shuffle(pts.begin(), pts.end(), rng);
    const std::vector<Vec3f> part(pts.begin(), pts.begin() + std::ptrdiff_t(pts.size() / 2 + round));
    for (FeatureClass cls : {kCorner, kSurface}) {
      map.insert(cls, part, at(0, 0, 0));
      for (const Vec3f& p : part) leaves[int(cls)].insert(voxel_key(p, 1.0f / leaf[int(cls)]));
      EXPECT_EQ(map.size(cls), leaves[int(cls)].size());
      std::set<uint64_t> held;
      for (const Vec3f& p : map.points(cls)) held.insert(voxel_key(p, 1.0f / leaf[int(cls)]));
      EXPECT_EQ(held, leaves[int(cls)]) << "round " << round;
    }
  }
}

// One point at the centre of each 50 m cube with |i|, |j|, |k| <= 4.
FeatureMap cube_centres(const FeatureMapParams& params) {
  FeatureMap map(params);
  std::vector<Vec3f> pts;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) pts.push_back({50.0f * i, 50.0f * j, 50.0f * k});
  map.insert(kCorner, pts, at(0, 0, 0));
  return map;
}

bool visible(const FeatureMap& map, Vec3f p) {
  Vec3f found;
  float d2;
  return map.nearest(kCorner, p, 1, 1e-6f, &found, &d2) == 1;
}

TEST(FeatureMap, CubeWindowsSelectTheRightCubes) {
  for (int hz : {2, 1}) {  // loam_velodyne's 5x5x5, A-LOAM's 5x5x3 (z is up)
    FeatureMapParams params;
    params.half_extent[2] = hz;
    FeatureMap map = cube_centres(params);
    EXPECT_EQ(map.window_size(kCorner), 0u);  // no window yet
    map.set_window(at(60, -30, 24.9));         // the sensor's cube is (1, -1, 0)
    std::size_t expected = 0;
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int k = -4; k <= 4; ++k) {
          const bool in = std::abs(i - 1) <= 2 && std::abs(j + 1) <= 2 && std::abs(k) <= hz;
          expected += in;
          EXPECT_EQ(visible(map, {50.0f * i, 50.0f * j, 50.0f * k}), in) << i << " " << j << " " << k;
        }
    EXPECT_EQ(expected, hz == 2 ? 125u : 75u);
    EXPECT_EQ(map.window_size(kCorner), expected);
    EXPECT_EQ(map.size(kCorner), 729u);
  }
}

TEST(FeatureMap, CubeIndexIsFloorOfShiftedCoordinate) {
  // Cube i spans [50 i - 25, 50 i + 25): with a window of the sensor's cube only, a point is visible iff it
  // shares the sensor's cube.
  FeatureMapParams params;
  for (int& h : params.half_extent) h = 0;
  FeatureMap map(params);
  const std::vector<Vec3f> pts = {{24.99f, 0, 0}, {25.0f, 0, 0}, {-25.0f, 0, 0}, {-25.01f, 0, 0}};
  map.insert(kCorner, pts, at(0, 0, 0));
  map.set_window(at(0, 0, 0));
  EXPECT_TRUE(visible(map, pts[0]));
  EXPECT_FALSE(visible(map, pts[1]));
  EXPECT_TRUE(visible(map, pts[2]));
  EXPECT_FALSE(visible(map, pts[3]));
  EXPECT_EQ(map.window_size(kCorner), 2u);
  map.set_window(at(-25.5, 0, 0));
  EXPECT_TRUE(visible(map, pts[3]));
  EXPECT_EQ(map.window_size(kCorner), 1u);
}

TEST(FeatureMap, FovTestKeepsCubesWithACornerWithin60DegreesOfHorizontal) {
  FeatureMapParams params;
  params.fov_test = true;
  FeatureMap map = cube_centres(params);
  // The sensor at (s, s, 0): the lowest corner of cube (0, 0, 2) that is farthest out, (-25, -25, 75), is at
  // atan(75 / (sqrt(2) (25 + s))) elevation: 61.0 degrees for s = 4.4, 59.0 degrees for s = 6.9. Every other
  // corner of that cube is higher.
  const auto elevation = [](double s) { return std::atan2(75.0, std::sqrt(2.0) * (25.0 + s)) * 180 / M_PI; };
  ASSERT_NEAR(elevation(4.4), 61.0, 0.05);
  ASSERT_NEAR(elevation(6.9), 59.0, 0.05);
  map.set_window(at(4.4, 4.4, 0));
  EXPECT_FALSE(visible(map, {0, 0, 100}));
  EXPECT_FALSE(visible(map, {0, 0, -100}));
  EXPECT_TRUE(visible(map, {0, 0, 50}));    // corner (-25, -25, 25): 30 degrees
  EXPECT_TRUE(visible(map, {50, 0, 100}));  // corner (75, -25, 75): 42 degrees
  EXPECT_TRUE(visible(map, {0, 0, 0}));
  map.set_window(at(6.9, 6.9, 0));
  EXPECT_TRUE(visible(map, {0, 0, 100}));
  EXPECT_TRUE(visible(map, {0, 0, -100}));

  // Every cube of the window against the elevation rule written out: kept iff a corner is strictly within
  // +-60 degrees of horizontal.
  map.set_window(at(4.4, 4.4, 0));
  std::size_t kept = 0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k) {
        bool in = false;
        for (int c = 0; c < 8; ++c) {
          const double x = 50 * i + (c & 1 ? 25 : -25) - 4.4, y = 50 * j + (c & 2 ? 25 : -25) - 4.4;
          const double z = 50 * k + (c & 4 ? 25 : -25);
          in |= std::abs(std::atan2(z, std::hypot(x, y))) < 60 * M_PI / 180;
        }
        kept += in;
        EXPECT_EQ(visible(map, {50.0f * i, 50.0f * j, 50.0f * k}), in) << i << " " << j << " " << k;
      }
  EXPECT_EQ(map.window_size(kCorner), kept);
  EXPECT_LT(kept, 125u);

  // The 10 m point follows the sensor's z axis (loam_velodyne transforms it with the pose): pitched by 90
  // degrees, "up" is the world's x axis, so the cubes straight above are level and those along x are not.
  Eigen::Isometry3d pitched = at(4.4, 4.4, 0);
  pitched.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  map.set_window(pitched);
  EXPECT_TRUE(visible(map, {0, 0, 100}));
  EXPECT_FALSE(visible(map, {100, 0, 0}));
}

TEST(FeatureMap, BoxCropDeletesForGood) {
  FeatureMapParams params;
  params.window = MapWindow::kBox;
  params.box_half = 10;
  FeatureMap map(params);
  std::vector<Vec3f> row;
  for (int i = -30; i <= 30; ++i) row.push_back({float(i) + 0.5f, 0.5f, 0.5f});  // one per 0.4 m leaf
  map.insert(kSurface, row, at(0, 0, 0));
  EXPECT_EQ(map.size(kSurface), 20u);  // x = -9.5 .. 9.5: new points outside the box are dropped too
  map.insert(kSurface, {}, at(15, 0, 0));  // box [5, 25]: keeps x = 5.5 .. 9.5
  EXPECT_EQ(map.size(kSurface), 5u);
  map.set_window(at(0, 0, 0));  // back: the deleted points stay deleted
  EXPECT_EQ(map.window_size(kSurface), 5u);
  EXPECT_FALSE(visible(map, {0.5f, 0.5f, 0.5f}));
  map.set_window(at(-2, 0, 0));  // window = box [-12, 8]: x = 5.5 .. 7.5
  EXPECT_EQ(map.window_size(kSurface), 3u);
  Vec3f p;
  float d2;
  EXPECT_EQ(map.nearest(kSurface, {7.5f, 0.5f, 0.5f}, 1, 1.0f, &p, &d2), 1);
  EXPECT_EQ(map.nearest(kSurface, {8.5f, 0.5f, 0.5f}, 1, 1.0f, &p, &d2), 0);  // 8.5 lies outside the window
  EXPECT_EQ(map.size(kCorner), 0u);  // each class is cropped when it receives points
}

bool identical(const std::vector<Vec3f>& a, const std::vector<Vec3f>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), same);
}

TEST(FeatureMap, ContentDoesNotDependOnOrder) {
  std::mt19937 rng(5);
  std::vector<std::vector<Vec3f>> frames;
  for (int f = 0; f < 3; ++f) {
    std::uniform_real_distribution<float> u(10 * f, 10 * f + 9.5f);  // frames 0.5 m apart: disjoint leaves
    std::vector<Vec3f> pts(20000);
    for (Vec3f& p : pts) p = {u(rng), u(rng) - 10 * f, 0.01f * u(rng)};
    frames.push_back(pts);
  }
  FeatureMapParams params;
  const auto build = [&](const std::vector<int>& order, bool shuffle) {
    FeatureMap map(params);
    std::mt19937 shuffler(11);
    for (int f : order) {
      std::vector<Vec3f> pts = frames[f];
      if (shuffle) std::shuffle(pts.begin(), pts.end(), shuffler);
      map.insert(kSurface, pts, at(0, 0, 0));
    }
    return map.points(kSurface);
  };
  const std::vector<Vec3f> reference = build({0, 1, 2}, false);
  EXPECT_TRUE(identical(build({0, 1, 2}, false), reference));
  EXPECT_TRUE(identical(build({0, 1, 2}, true), reference));  // the order within a frame does not matter
  EXPECT_TRUE(identical(build({2, 0, 1}, true), reference));  // nor that of frames in disjoint leaves
}

TEST(FeatureMap, NearestIndependentOfThreadCount) {
  FeatureMapParams params;
  FeatureMap map(params);
  std::mt19937 rng(9);
  const std::vector<Vec3f> cloud = mixed_cloud(rng, 60000);
  map.insert(kSurface, cloud, at(0, 0, 0));
  map.set_window(at(0, 0, 0));
  const std::vector<Vec3f> queries = queries_near(cloud, rng, 20000);
  const auto run = [&](int threads) {
    std::vector<Vec3f> p(5 * queries.size());
    std::vector<float> d2(5 * queries.size(), -1.0f);
    std::vector<int> n(queries.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
    for (int i = 0; i < int(queries.size()); ++i)
      n[i] = map.nearest(kSurface, queries[i], 5, 1.0f, &p[5 * i], &d2[5 * i]);
    return std::make_tuple(n, d2, p);
  };
  const auto one = run(1);
  for (int threads : {2, 3}) {
    const auto many = run(threads);
    EXPECT_EQ(std::get<0>(many), std::get<0>(one));
    EXPECT_EQ(std::get<1>(many), std::get<1>(one));
    EXPECT_TRUE(identical(std::get<2>(many), std::get<2>(one)));
  }
}

// Not a check but a measurement: ~200k surface points (ground and walls at a 0.4 m leaf), 5 neighbours within
// 1 m, queries within 0.2 m of the surfaces, on one thread and on OMP_NUM_THREADS. In random order every cell
// is a cache miss; in scan order (by range ring, then azimuth, as a sweep's points come) neighbours share cells.
TEST(FeatureMap, TimingOf200kSurfaceMap) {
  FeatureMapParams params;
  FeatureMap map(params);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<Vec3f> cloud;
  for (int i = 0; i < 400000; ++i) {
    const float x = 60 * u(rng), y = 60 * u(rng);
    if (i % 4 != 3) cloud.push_back({x, y, 0.05f * u(rng)});
    else cloud.push_back({float(int(x / 15) * 15) + 0.05f * u(rng), y, 5 + 5 * u(rng)});
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (int f = 0; f < 10; ++f)
    map.insert(kSurface, std::vector<Vec3f>(cloud.begin() + f * 40000, cloud.begin() + (f + 1) * 40000),
               at(0, 0, 0));
  const auto t1 = std::chrono::steady_clock::now();
  map.set_window(at(0, 0, 0));
  std::vector<Vec3f> queries;
  for (int i = 0; i < 400000; ++i) {
    const Vec3f& p = cloud[rng() % cloud.size()];
    queries.push_back({p.x + 0.2f * u(rng), p.y + 0.2f * u(rng), p.z + 0.2f * u(rng)});
  }
  const auto time_queries = [&](const char* order, int threads) {
    long found = 0;
    const auto s = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) reduction(+ : found)
    for (int i = 0; i < int(queries.size()); ++i) {
      Vec3f p[5];
      float d2[5];
      found += map.nearest(kSurface, queries[i], 5, 1.0f, p, d2) == 5;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s).count();
    std::printf("  %s order, %d thread(s): %.3f us per query, %.2f M queries/s, %.1f%% with 5 neighbours\n",
                order, threads, 1e6 * seconds / queries.size(), queries.size() / seconds / 1e6,
                100.0 * found / queries.size());
  };
  std::printf("  map of %zu surface points, 10 inserts of 40k points: %.1f ms each\n", map.size(kSurface),
              std::chrono::duration<double, std::milli>(t1 - t0).count() / 10);
  time_queries("random", 1);
  time_queries("random", omp_get_max_threads());
  const auto scan_order = [](const Vec3f& p) {
    return std::make_pair(int(std::hypot(p.x, p.y) / 0.5f), std::atan2(p.y, p.x));
  };
  std::sort(queries.begin(), queries.end(),
            [&](const Vec3f& a, const Vec3f& b) { return scan_order(a) < scan_order(b); });
  time_queries("scan", 1);
  time_queries("scan", omp_get_max_threads());
  EXPECT_GT(map.size(kSurface), 150000u);
}

}  // namespace
}  // namespace canyon::mapping
