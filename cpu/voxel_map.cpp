#include "cpu/voxel_map.hpp"

#include "core/math/voxel_key.hpp"
#include "cpu/group_by_voxel.hpp"

namespace canyon::cpu {

GaussianVoxelMap build_voxel_map(const PointCloud& cloud, float resolution, int threads) {
  const float inv = 1.0f / resolution;
  std::vector<uint64_t> keys(cloud.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < int64_t(cloud.size()); ++i) keys[i] = voxel_key(cloud.points[i], inv);
  const VoxelGrouping g = group_by_voxel(keys);
  const std::size_t n = g.keys.size();
  std::vector<Vec3d> sums(n, Vec3d{0, 0, 0});
  std::vector<Sym3d> cov_sums(n, Sym3d{0, 0, 0, 0, 0, 0});
  GaussianVoxelMap map;
  map.resolution = resolution;
  map.keys = g.keys;
  map.counts.assign(n, 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const uint32_t v = g.voxel_of[i];
    if (v == kNoVoxel) continue;
    sums[v] = sums[v] + cast_v3<double>(cloud.points[i]);
    cov_sums[v] = cov_sums[v] + cast_sym<double>(cloud.covariances[i]);
    ++map.counts[v];
  }
  map.means.resize(n);
  map.covariances.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double w = 1.0 / map.counts[v];
    map.means[v] = cast_v3<float>(w * sums[v]);
    map.covariances[v] = cast_sym<float>(scaled(cov_sums[v], w));
  }
  map.index.reserve(n);
  for (std::size_t v = 0; v < n; ++v) map.index.emplace(map.keys[v], uint32_t(v));
  return map;
}

}  // namespace canyon::cpu
