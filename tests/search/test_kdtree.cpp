// KdTree's answers: exact against a brute-force scan, and the same whether the tree is one nanoflann tree
// or several parts built on several threads (core/search/kdtree.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "core/math/distance.hpp"
#include "core/search/kdtree.hpp"

namespace canyon {
namespace {

// A street-sized scatter plus a lattice with every third node doubled, so that many distances tie.
std::vector<Vec3f> test_cloud() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> xy(-40.0f, 40.0f), z(-2.0f, 10.0f);
  std::vector<Vec3f> points;
  for (int i = 0; i < 30000; ++i) points.push_back({xy(rng), xy(rng), z(rng)});
  for (int x = 0; x < 24; ++x) {
    for (int y = 0; y < 24; ++y) {
      for (int h = 0; h < 10; ++h) {
        const Vec3f p{0.5f * float(x), 0.5f * float(y), 0.5f * float(h)};
        points.push_back(p);
        if ((x + y + h) % 3 == 0) points.push_back(p);
      }
    }
  }
  return points;
}

// The k nearest by (squared distance, index), the order KdTree promises.
std::vector<uint32_t> brute_force_knn(const std::vector<Vec3f>& points, Vec3f q, int k) {
  std::vector<uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](uint32_t a, uint32_t b) {
    return neighbor_before(squared_distance(q, points[a]), a, squared_distance(q, points[b]), b);
  });
  order.resize(std::size_t(k));
  return order;
}

std::vector<Vec3f> queries(const std::vector<Vec3f>& points) {
  std::vector<Vec3f> out;
  for (std::size_t i = 0; i < points.size(); i += 97) {
    out.push_back(points[i]);  // a query on a point, and one beside it
    out.push_back({points[i].x + 0.13f, points[i].y - 0.21f, points[i].z + 0.05f});
  }
  return out;
}

TEST(KdTree, KnnIsExactAndTheSameForAnyNumberOfParts) {
  const std::vector<Vec3f> points = test_cloud();
  const std::vector<Vec3f> qs = queries(points);
  const KdTree one(points, 1);
  for (int threads : {2, 4, 16}) {
    const KdTree parts(points, threads);
    for (int k : {1, 10, 20}) {
      const std::size_t n = std::size_t(k);
      std::vector<uint32_t> a(n), b(n);
      std::vector<float> da(n), db(n);
      for (std::size_t i = 0; i < qs.size(); ++i) {
        ASSERT_EQ(one.knn(qs[i], k, a.data(), da.data()), k);
        ASSERT_EQ(parts.knn(qs[i], k, b.data(), db.data()), k);
        ASSERT_EQ(a, b) << "query " << i << ", k = " << k << ", " << threads << " threads";
        ASSERT_EQ(da, db);
        if (i % 7 == 0) ASSERT_EQ(a, brute_force_knn(points, qs[i], k)) << "query " << i << ", k = " << k;
      }
    }
  }
}

TEST(KdTree, CappedNearestIsExactAndTheSameForAnyNumberOfParts) {
  const std::vector<Vec3f> points = test_cloud();
  const std::vector<Vec3f> qs = queries(points);
  const KdTree one(points, 1);
  const KdTree parts(points, 8);
  std::size_t found = 0;
  for (float cap : {0.01f, 0.09f, 1.0f}) {
    for (const Vec3f& q : qs) {
      uint32_t ia = 0, ib = 0;
      float da = 0, db = 0;
      const bool a = one.nearest(q, cap, ia, da), b = parts.nearest(q, cap, ib, db);
      ASSERT_EQ(a, b);
      const uint32_t best = brute_force_knn(points, q, 1)[0];
      ASSERT_EQ(a, squared_distance(q, points[best]) <= cap);
      if (!a) continue;
      ++found;
      EXPECT_EQ(ia, best);
      EXPECT_EQ(ib, best);
      EXPECT_EQ(da, db);
    }
  }
  EXPECT_GT(found, qs.size());  // the caps both keep and refuse
}

TEST(KdTree, SmallCloudsAndEmptyCloudsTakeAnyThreadCount) {
  const std::vector<Vec3f> few{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  const KdTree tree(few, 16);
  uint32_t idx[3];
  float d[3];
  ASSERT_EQ(tree.knn({0.9f, 0.1f, 0}, 3, idx, d), 3);
  EXPECT_EQ(idx[0], 1u);
  EXPECT_EQ(idx[1], 0u);
  EXPECT_EQ(idx[2], 2u);
  const std::vector<Vec3f> none;
  const KdTree empty(none, 16);
  EXPECT_EQ(empty.knn({0, 0, 0}, 3, idx, d), 0);
  uint32_t i;
  float di;
  EXPECT_FALSE(empty.nearest({0, 0, 0}, 1.0f, i, di));
}

}  // namespace
}  // namespace canyon
