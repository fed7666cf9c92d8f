// Scan-to-scan correspondences (C.1) on the real HDL-32E pair: ScanMatcher, which searches the rings of
// the reference near the query, finds exactly the nearest point of a brute-force search and the partners of
// the originals' plain walk along the ring-ordered reference (written out below as the spec gives it), with
// and without NOTE C.1's bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/features/feature_matchers.hpp"
#include "core/io/scan_io.hpp"
#include "core/math/distance.hpp"
#include "core/registration/feature_solver.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::features {
namespace {

FeatureSet features_of(const char* file) {
  ScanLineParams sp;
  sp.fan = lidar_fan("hdl32e");
  return extract_features(make_scan_lines(read_scan(test::data_dir() / file), sp), ExtractionParams{});
}

// The partners of query q (nearest reference point j) by the plain walks: line -> l, plane -> l and m.
struct Partners {
  std::size_t l, m;
};
Partners plain_walk(FeatureFactorKind kind, const FeatureCloud& ref, Vec3f q, std::size_t j, std::size_t bound,
                    const ScanMatchParams& p) {
  const auto ring = [&](std::size_t k) { return int(ref.ring[k]); };
  const int scan = ring(j);
  float best_l = p.max_squared_distance, best_m = p.max_squared_distance;
  Partners out{ref.size(), ref.size()};
  for (std::size_t k = j + 1; k < bound; ++k) {
    if (ring(k) > scan + p.ring_window) break;
    const float d = squared_distance(ref.points[k], q);
    if (kind == FeatureFactorKind::kLine) {
      if (ring(k) > scan && d < best_l) best_l = d, out.l = k;
    } else if (ring(k) <= scan && d < best_l) {
      best_l = d, out.l = k;
    } else if (ring(k) > scan && d < best_m) {
      best_m = d, out.m = k;
    }
  }
  for (std::size_t k = j; k-- > 0;) {
    if (ring(k) < scan - p.ring_window) break;
    const float d = squared_distance(ref.points[k], q);
    if (kind == FeatureFactorKind::kLine) {
      if (ring(k) < scan && d < best_l) best_l = d, out.l = k;
    } else if (ring(k) >= scan && d < best_l) {
      best_l = d, out.l = k;
    } else if (ring(k) < scan && d < best_m) {
      best_m = d, out.m = k;
    }
  }
  return out;
}

void expect_plain_walk_partners(FeatureFactorKind kind, const FeatureCloud& queries, const FeatureCloud& reference,
                                bool fixed_bound) {
  ScanMatchParams params;
  params.fixed_forward_bound = fixed_bound;
  const ScanReference ref(reference, 2);
  const ScanMatcher matcher(kind, queries, ref, params);
  // A small motion, so that the queries do not sit on reference points.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, -0.1, 0.02);
  const SweepPose pose = sweep_pose(T);
  const std::size_t bound = fixed_bound ? reference.size() : std::min(queries.size(), reference.size());
  std::size_t matched = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const FeatureFactor f = matcher.match(i, pose);
    const Vec3f q = apply(interpolate_pose(pose, queries.s[i]), queries.points[i]);
    std::size_t j = reference.size();  // the nearest by brute force: the least (distance, index) within the gate
    float dj = params.max_squared_distance;
    for (std::size_t k = 0; k < reference.size(); ++k) {
      const float d = squared_distance(reference.points[k], q);
      if (d < dj || (d == dj && j == reference.size())) dj = d, j = k;
    }
    if (j == reference.size()) {
      EXPECT_EQ(f.kind, FeatureFactorKind::kNone) << i;
      continue;
    }
    const Partners w = plain_walk(kind, reference, q, j, bound, params);
    if (kind == FeatureFactorKind::kLine) {
      if (w.l == reference.size()) {
        EXPECT_EQ(f.kind, FeatureFactorKind::kNone) << i;
        continue;
      }
      ASSERT_EQ(f.kind, FeatureFactorKind::kLine) << i;
      EXPECT_EQ(f.a.x, reference.points[j].x) << i;
      EXPECT_EQ(f.a.y, reference.points[j].y) << i;
      EXPECT_EQ(f.a.z, reference.points[j].z) << i;
      EXPECT_EQ(f.b.x, reference.points[w.l].x) << i;
      EXPECT_EQ(f.b.y, reference.points[w.l].y) << i;
      EXPECT_EQ(f.b.z, reference.points[w.l].z) << i;
      ++matched;
      continue;
    }
    if (w.l == reference.size() || w.m == reference.size()) {
      EXPECT_EQ(f.kind, FeatureFactorKind::kNone) << i;
      continue;
    }
    const Vec3f a = reference.points[j];
    const Vec3f n = cross(reference.points[w.l] - a, reference.points[w.m] - a);
    const float len = std::sqrt(squared_norm(n));
    if (!(len > 0.0f)) continue;
    ASSERT_EQ(f.kind, FeatureFactorKind::kPlane) << i;
    EXPECT_EQ(f.a.x, ((1.0f / len) * n).x) << i;
    EXPECT_EQ(f.a.y, ((1.0f / len) * n).y) << i;
    EXPECT_EQ(f.a.z, ((1.0f / len) * n).z) << i;
    ++matched;
  }
  std::cout << "[scan matcher] " << (kind == FeatureFactorKind::kLine ? "lines" : "planes") << ", "
            << (fixed_bound ? "whole reference" : "NOTE C.1 bound") << ": " << matched << " of " << queries.size()
            << " queries matched\n";
  EXPECT_GT(matched, queries.size() / 2);
}

TEST(ScanMatcher, FindsThePartnersOfThePlainWalk) {
  const char* a = "fast_gicp_pair/251370668.pcd";
  const char* b = "fast_gicp_pair/251371071.pcd";
  CANYON_REQUIRE_DATA(a);
  const FeatureSet reference = features_of(a), current = features_of(b);
  for (const bool fixed : {false, true}) {
    expect_plain_walk_partners(FeatureFactorKind::kLine, current.sharp, reference.less_sharp, fixed);
    expect_plain_walk_partners(FeatureFactorKind::kPlane, current.flat, reference.less_flat, fixed);
    // Many more queries than the quotas give, so that the walks cross most of the reference.
    expect_plain_walk_partners(FeatureFactorKind::kPlane, current.less_flat, reference.less_flat, fixed);
  }
}

// MapMatcher keeping each query's neighbourhood gives the factors of one that searches the map every time,
// over a solve-like sequence of poses: small steps, and jumps beyond the margin that refill the balls.
TEST(MapMatcher, ReusedNeighbourhoodsGiveTheMapsOwnFactors) {
  const char* a = "fast_gicp_pair/251370668.pcd";
  const char* b = "fast_gicp_pair/251371071.pcd";
  CANYON_REQUIRE_DATA(a);
  const FeatureSet reference = features_of(a), current = features_of(b);
  mapping::FeatureMapParams mp;
  mapping::FeatureMap map(mp);
  map.insert(mapping::FeatureClass::kCorner, reference.less_sharp.points, Eigen::Isometry3d::Identity());
  map.insert(mapping::FeatureClass::kSurface, reference.less_flat.points, Eigen::Isometry3d::Identity());
  map.set_window(Eigen::Isometry3d::Identity());
  const FeatureMapNeighbors corners(map, mapping::FeatureClass::kCorner);
  const FeatureMapNeighbors surfaces(map, mapping::FeatureClass::kSurface);
  const MapMatchParams params;
  struct Case {
    FeatureFactorKind kind;
    const std::vector<Vec3f>& queries;
    const MapNeighbors& map;
  };
  for (const Case& c : {Case{FeatureFactorKind::kLine, current.less_sharp.points, corners},
                        Case{FeatureFactorKind::kPlane, current.less_flat.points, surfaces}}) {
    const MapMatcher plain(c.queries, c.map, c.kind, params, false), reusing(c.queries, c.map, c.kind, params, true);
    std::size_t factors = 0;
    for (int step = 0; step < 8; ++step) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      const double jump = step == 4 ? 0.3 : 0.0;
      T.linear() = Eigen::AngleAxisd(0.002 * step, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3d(0.03 * step + jump, -0.02 * step, 0.01 * step);
      const SweepPose pose = sweep_pose(T);
      for (std::size_t i = 0; i < c.queries.size(); ++i) {
        const FeatureFactor x = plain.match(i, pose), y = reusing.match(i, pose);
        ASSERT_EQ(x.kind, y.kind) << "step " << step << " query " << i;
        factors += x.kind != FeatureFactorKind::kNone;
        ASSERT_TRUE(x.a.x == y.a.x && x.a.y == y.a.y && x.a.z == y.a.z) << "step " << step << " query " << i;
        ASSERT_TRUE(x.b.x == y.b.x && x.b.y == y.b.y && x.b.z == y.b.z) << "step " << step << " query " << i;
      }
    }
    EXPECT_GT(factors, 8 * c.queries.size() / 4);
  }
}

}  // namespace
}  // namespace canyon::features
