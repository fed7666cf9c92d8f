// The grid search of cuda/grid_search.hpp run on the host (it is host/device code): whenever it says its
// answer is exact, the answer must equal the CPU k-d tree's, ties and all. Needs no GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/search/kdtree.hpp"
#include "cuda/grid_search.hpp"

namespace canyon::cuda {
namespace {

// A host copy of the device grid: points grouped by cell, and a table from cell key to run.
struct HostGrid {
  std::vector<GridPoint> points;
  std::vector<CellSlot> slots;
  GridParams params;

  HostGrid(const std::vector<Vec3f>& cloud, float cell) {
    params.inv_cell = 1.0f / cell;
    std::vector<std::pair<uint64_t, uint32_t>> keyed;
    for (uint32_t i = 0; i < cloud.size(); ++i) keyed.push_back({voxel_key(cloud[i], params.inv_cell), i});
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    slots.assign(cell_table_slots(cloud.size()), CellSlot{kInvalidVoxelKey, {0, 0}});
    params.lo = {INT32_MAX, INT32_MAX, INT32_MAX};
    params.hi = {INT32_MIN, INT32_MIN, INT32_MIN};
    for (uint32_t i = 0; i < keyed.size(); ++i) {
      const Vec3f p = cloud[keyed[i].second];
      points.push_back({p.x, p.y, p.z, keyed[i].second});
      const VoxelCoord c = voxel_coord(p, params.inv_cell);
      params.lo = {std::min(params.lo.x, c.x), std::min(params.lo.y, c.y), std::min(params.lo.z, c.z)};
      params.hi = {std::max(params.hi.x, c.x), std::max(params.hi.y, c.y), std::max(params.hi.z, c.z)};
      if (i > 0 && keyed[i - 1].first == keyed[i].first) continue;
      uint32_t end = i + 1;
      while (end < keyed.size() && keyed[end].first == keyed[i].first) ++end;
      uint32_t slot = cell_slot(keyed[i].first, uint32_t(slots.size() - 1));
      while (slots[slot].key != kInvalidVoxelKey) slot = (slot + 1) & uint32_t(slots.size() - 1);
      slots[slot] = CellSlot{keyed[i].first, CellRun{i, end - i}};
    }
  }
  GridView view() const { return GridView{params, CellTableView{slots.data(), uint32_t(slots.size() - 1)}, points.data()}; }
};

std::vector<Vec3f> random_cloud(std::mt19937& rng, int n, float extent) {
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Vec3f> c(n);
  for (auto& p : c) p = {u(rng), u(rng), 0.2f * u(rng)};
  return c;
}

// Points on a lattice whose spacing divides the cell edge, each twice: distances tie everywhere and
// points sit exactly on cell faces.
std::vector<Vec3f> lattice_cloud() {
  std::vector<Vec3f> c;
  for (int x = -6; x <= 6; ++x)
    for (int y = -6; y <= 6; ++y)
      for (int z = 0; z < 3; ++z)
        for (int copy = 0; copy < 2; ++copy) c.push_back({0.5f * x, 0.5f * y, 0.5f * z});
  return c;
}

int compare_with_kdtree(const std::vector<Vec3f>& cloud, float cell, int k, int max_shell, int* settled) {
  const HostGrid grid(cloud, cell);
  const KdTree tree(cloud);
  std::vector<uint32_t> idx(k);
  std::vector<float> dist(k);
  int mismatches = 0;
  *settled = 0;
  for (const Vec3f& q : cloud) {
    NeighborList best;
    best.reset(k);
    if (!search_grid(grid.view(), q, INFINITY, max_shell, best)) continue;
    ++*settled;
    tree.knn(q, k, idx.data(), dist.data());
    bool same = best.count == k;
    for (int j = 0; same && j < k; ++j) same = best.index[j] == idx[j] && best.dist[j] == dist[j];
    mismatches += same ? 0 : 1;
  }
  return mismatches;
}

TEST(GridSearch, ExactAnswersMatchTheKdTree) {
  std::mt19937 rng(5);
  const std::vector<Vec3f> cloud = random_cloud(rng, 3000, 8.0f);
  for (float cell : {0.5f, 1.0f, 3.0f}) {
    for (int k : {1, 10, 32}) {
      int settled = 0;
      EXPECT_EQ(compare_with_kdtree(cloud, cell, k, 1 << 20, &settled), 0) << "cell " << cell << " k " << k;
      EXPECT_EQ(settled, int(cloud.size())) << "an unlimited search always settles";
      EXPECT_EQ(compare_with_kdtree(cloud, cell, k, 1, &settled), 0) << "cell " << cell << " k " << k;
      // Cells of a metre or more hold enough points for one shell to settle some queries.
      if (cell >= 1.0f) EXPECT_GT(settled, 0) << "cell " << cell << " k " << k;
    }
  }
}

TEST(GridSearch, TiesAndPointsOnCellFacesFollowTheIndexOrder) {
  const std::vector<Vec3f> cloud = lattice_cloud();
  for (float cell : {0.5f, 1.0f, 0.25f}) {
    for (int k : {3, 10, 27}) {
      int settled = 0;
      EXPECT_EQ(compare_with_kdtree(cloud, cell, k, 1 << 20, &settled), 0) << "cell " << cell << " k " << k;
      EXPECT_EQ(compare_with_kdtree(cloud, cell, k, 1, &settled), 0) << "cell " << cell << " k " << k;
    }
  }
}

TEST(GridSearch, CappedNearestMatchesTheKdTree) {
  std::mt19937 rng(9);
  const std::vector<Vec3f> cloud = random_cloud(rng, 2000, 15.0f);
  const std::vector<Vec3f> queries = random_cloud(rng, 2000, 25.0f);
  const HostGrid grid(cloud, 1.0f);
  const KdTree tree(cloud);
  for (float max_distance : {0.3f, 1.0f, 2.5f}) {
    const float max_sq = max_distance * max_distance;
    int found = 0;
    for (const Vec3f& q : queries) {
      NearestNeighbor best;  // what G-ICP's correspondence search on the device keeps
      ASSERT_TRUE(search_grid(grid.view(), q, max_sq, 1 << 20, best));
      uint32_t j;
      float d2;
      const bool cpu_found = tree.nearest(q, max_sq, j, d2);
      ASSERT_EQ(best.count == 1, cpu_found);
      if (cpu_found) {
        EXPECT_EQ(best.index, j);
        EXPECT_EQ(best.dist, d2);
        ++found;
      }
    }
    EXPECT_GT(found, 0);
  }
}

// Every query of the lattice ties with its duplicate (and its neighbours with each other): the register-held
// nearest keeps the lower index, as a list of one does.
TEST(GridSearch, NearestNeighborKeepsTheListsTieOrder) {
  const std::vector<Vec3f> cloud = lattice_cloud();
  const HostGrid grid(cloud, 1.0f);
  for (const Vec3f& p : cloud) {
    for (const Vec3f q : {p, Vec3f{p.x + 0.25f, p.y, p.z}, Vec3f{p.x + 0.25f, p.y + 0.25f, p.z + 0.25f}}) {
      NearestNeighbor nearest;
      NeighborList list;
      list.reset(1);
      ASSERT_TRUE(search_grid(grid.view(), q, 0.5f, 1 << 20, nearest));
      ASSERT_TRUE(search_grid(grid.view(), q, 0.5f, 1 << 20, list));
      ASSERT_EQ(nearest.count, list.count);
      if (list.count == 1) EXPECT_EQ(nearest.index, list.index[0]);
    }
  }
}

TEST(GridSearch, QueriesBeyondTheKeyRangeFindNothing) {
  const std::vector<Vec3f> cloud = lattice_cloud();
  const HostGrid grid(cloud, 1.0f);
  NeighborList best;
  best.reset(1);
  EXPECT_TRUE(search_grid(grid.view(), Vec3f{3e6f, 0.0f, 0.0f}, INFINITY, 4, best));
  EXPECT_EQ(best.count, 0);
  EXPECT_TRUE(search_grid(grid.view(), Vec3f{NAN, 0.0f, 0.0f}, INFINITY, 4, best));
  EXPECT_EQ(best.count, 0);
}

}  // namespace
}  // namespace canyon::cuda
