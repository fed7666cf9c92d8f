#include "cpu/voxel_map.hpp"

#include "core/math/voxel_key.hpp"
#include "cpu/group_by_voxel.hpp"

namespace canyon::cpu {
namespace {

VoxelScratch& voxel_map_scratch() {
  thread_local VoxelScratch scratch;
  return scratch;
}

std::vector<std::size_t>& segment_ends(const std::vector<PlacedCloud>& clouds) {
  thread_local std::vector<std::size_t> ends;
  ends.clear();
  std::size_t total = 0;
  for (const auto& c : clouds) ends.push_back(total += c.cloud->size());
  return ends;
}

// Groups the moved points by voxel: fills the map's keys, zeroes its counts and sizes its means and
// covariances. Callers then count and sum each voxel's points in point order, the order the CUDA backend's
// sorted runs sum them in, into map.counts, s.sums and s.moments (zeroed here).
const VoxelGrouping& group_points(const std::vector<PlacedCloud>& clouds, const std::vector<std::size_t>& ends,
                                  float resolution, int threads, GaussianVoxelMap& map, VoxelScratch& s) {
  const float inv = 1.0f / resolution;
  std::vector<uint64_t>& keys = s.keys;
  VoxelGrouping& g = s.grouping;
  keys.resize(ends.empty() ? 0 : ends.back());
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    const PointCloud& cloud = *clouds[c].cloud;
    const Rigidf T = clouds[c].T_map_cloud;
    uint64_t* out = keys.data() + (c == 0 ? 0 : ends[c - 1]);
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int64_t i = 0; i < int64_t(cloud.size()); ++i) out[i] = voxel_key(apply(T, cloud.points[i]), inv);
  }
  group_by_voxel(s, threads);
  map.resolution = resolution;
  map.keys = g.keys;
  map.counts.assign(g.keys.size(), 0);
  map.means.resize(g.keys.size());
  map.covariances.resize(g.keys.size());
  s.sums.assign(g.keys.size(), Vec3d{0, 0, 0});
  s.moments.assign(g.keys.size(), Sym3d{0, 0, 0, 0, 0, 0});
  return g;
}

}  // namespace

GaussianVoxelMap build_voxel_map(const std::vector<PlacedCloud>& clouds, float resolution, int threads) {
  GaussianVoxelMap map;
  VoxelScratch& s = voxel_map_scratch();
  const std::vector<std::size_t>& ends = segment_ends(clouds);
  const VoxelGrouping& g = group_points(clouds, ends, resolution, threads, map, s);
  std::vector<Vec3d>& sums = s.sums;
  std::vector<Sym3d>& cov_sums = s.moments;
  std::vector<uint32_t>& counts = map.counts;
  accumulate_by_voxel(g, ends.data(), ends.size(), threads, [&](std::size_t c, std::size_t i, uint32_t v) {
    const PointCloud& cloud = *clouds[c].cloud;
    const Rigidf& T = clouds[c].T_map_cloud;
    sums[v] = sums[v] + cast_v3<double>(apply(T, cloud.points[i]));
    cov_sums[v] = cov_sums[v] + cast_sym<double>(rotate(T.R, cloud.covariances[i]));
    ++counts[v];
  });
  const int64_t voxels = int64_t(map.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t v = 0; v < voxels; ++v) {
    const double w = 1.0 / map.counts[v];
    map.means[v] = cast_v3<float>(w * sums[v]);
    map.covariances[v] = cast_sym<float>(scaled(cov_sums[v], w));
  }
  map.index.reserve(map.size());
  for (std::size_t v = 0; v < map.size(); ++v) map.index.emplace(map.keys[v], uint32_t(v));
  return map;
}

GaussianVoxelMap build_ndt_voxel_map(const std::vector<PlacedCloud>& clouds, float resolution,
                                     const NdtVoxelParams& params, int threads) {
  GaussianVoxelMap map;
  VoxelScratch& s = voxel_map_scratch();
  const std::vector<std::size_t>& ends = segment_ends(clouds);
  const VoxelGrouping& g = group_points(clouds, ends, resolution, threads, map, s);
  std::vector<Vec3d>& sums = s.sums;
  std::vector<Sym3d>& scatters = s.moments;
  std::vector<uint32_t>& counts = map.counts;
  accumulate_by_voxel(g, ends.data(), ends.size(), threads, [&](std::size_t c, std::size_t i, uint32_t v) {
    const Vec3f p = apply(clouds[c].T_map_cloud, clouds[c].cloud->points[i]);
    sums[v] = sums[v] + cast_v3<double>(p);
    add_outer_product(scatters[v], p);
    ++counts[v];
  });
  map.index.reserve(map.size());
  for (std::size_t v = 0; v < map.size(); ++v) {
    if (ndt_voxel_distribution(sums[v], scatters[v], map.counts[v], params, map.means[v], map.covariances[v])) {
      map.index.emplace(map.keys[v], uint32_t(v));
    }
  }
  return map;
}

}  // namespace canyon::cpu
