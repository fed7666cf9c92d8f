// The OpenMP backend's voxel grouping cuts the keys into ranges, one a thread: downsampled clouds and voxel
// maps must come out bit for bit as one thread summing in point order makes them, whatever the thread count,
// with points out of the key range and one voxel holding a third of the cloud.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>

#include "core/math/voxel_key.hpp"
#include "cpu/downsample.hpp"
#include "cpu/voxel_map.hpp"

namespace canyon {
namespace {

constexpr float kLeaf = 0.5f;

// A street-like mix: 60k points on a ground plane, 40k on a wall, 50k crowded into one voxel, and a few far
// beyond the keys' reach.
PointCloud mixed_cloud() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-40.0f, 40.0f), tiny(0.01f, 0.4f), noise(-0.02f, 0.02f);
  PointCloud c;
  for (int i = 0; i < 150000; ++i) {
    Vec3f p;
    if (i % 3 == 0) p = Vec3f{0.1f + tiny(rng), 0.1f + tiny(rng), 0.1f + tiny(rng)};
    else if (i % 5 == 0) p = Vec3f{12.0f + noise(rng), u(rng), 0.2f * u(rng)};
    else p = Vec3f{u(rng), u(rng), -1.8f + noise(rng)};
    if (i % 9973 == 0 && i % 3 != 0) p.x = 3e9f;
    c.points.push_back(p);
    c.time.push_back(float(i) / 150000.0f * 0.1f);
    const float s = 0.01f * float(1 + i % 7);
    c.covariances.push_back(Sym3f{s, 0.1f * s, 0.0f, 2.0f * s, -0.2f * s, 0.5f * s});
  }
  return c;
}

bool same_bits(const void* a, const void* b, std::size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && same_bits(a.data(), b.data(), a.size() * sizeof(T));
}

TEST(VoxelGrouping, DownsamplingMatchesASerialPassInPointOrderOnAnyThreadCount) {
  const PointCloud cloud = mixed_cloud();
  // The reference: every voxel's sums in point order, voxels in key order.
  struct Sum {
    Vec3d p{0, 0, 0};
    double t = 0.0;
    uint32_t n = 0;
  };
  std::map<uint64_t, Sum> reference;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const uint64_t key = voxel_key(cloud.points[i], 1.0f / kLeaf);
    if (key == kInvalidVoxelKey) continue;
    Sum& s = reference[key];
    s.p = s.p + cast_v3<double>(cloud.points[i]);
    s.t += double(cloud.time[i]);
    ++s.n;
  }
  PointCloud expected;
  for (const auto& [key, s] : reference) {
    expected.points.push_back(cast_v3<float>((1.0 / s.n) * s.p));
    expected.time.push_back(float(s.t / s.n));
  }
  for (int threads : {1, 2, 3, 4, 7}) {
    const PointCloud down = cpu::downsample(cloud, DownsampleParams{kLeaf, 0.0f, 1e12f}, threads);
    EXPECT_TRUE(same_bits(down.points, expected.points)) << threads << " threads";
    EXPECT_TRUE(same_bits(down.time, expected.time)) << threads << " threads";
  }
}

TEST(VoxelGrouping, VoxelMapsAreTheSameBitsOnAnyThreadCount) {
  const PointCloud cloud = mixed_cloud();
  // Two copies, the second turned and moved.
  const Rigidf moved{{0.8f, -0.6f, 0.0f, 0.6f, 0.8f, 0.0f, 0.0f, 0.0f, 1.0f}, {3.0f, -1.0f, 0.5f}};
  const std::vector<cpu::PlacedCloud> clouds{{&cloud, {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}}}, {&cloud, moved}};
  const cpu::GaussianVoxelMap one = cpu::build_voxel_map(clouds, 1.0f, 1);
  const cpu::GaussianVoxelMap ndt_one = cpu::build_ndt_voxel_map(clouds, 1.0f, NdtVoxelParams{}, 1);
  ASSERT_GT(one.size(), 1000u);
  for (int threads : {2, 3, 4, 7}) {
    const cpu::GaussianVoxelMap many = cpu::build_voxel_map(clouds, 1.0f, threads);
    EXPECT_TRUE(same_bits(one.keys, many.keys)) << threads << " threads";
    EXPECT_TRUE(same_bits(one.counts, many.counts)) << threads << " threads";
    EXPECT_TRUE(same_bits(one.means, many.means)) << threads << " threads";
    EXPECT_TRUE(same_bits(one.covariances, many.covariances)) << threads << " threads";
    for (std::size_t v = 0; v < one.size(); v += 97) EXPECT_EQ(many.find(one.keys[v]), int64_t(v));
    const cpu::GaussianVoxelMap ndt = cpu::build_ndt_voxel_map(clouds, 1.0f, NdtVoxelParams{}, threads);
    EXPECT_TRUE(same_bits(ndt_one.keys, ndt.keys)) << threads << " threads";
    EXPECT_TRUE(same_bits(ndt_one.means, ndt.means)) << threads << " threads";
    EXPECT_TRUE(same_bits(ndt_one.covariances, ndt.covariances)) << threads << " threads";
  }
  // One voxel holds every third point.
  uint32_t largest = 0;
  for (uint32_t n : one.counts) largest = std::max(largest, n);
  EXPECT_EQ(largest, 50000u);
}

}  // namespace
}  // namespace canyon
