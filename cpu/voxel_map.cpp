#include "cpu/voxel_map.hpp"

#include "core/math/voxel_key.hpp"
#include "cpu/sort_by_voxel.hpp"

namespace canyon::cpu {

GaussianVoxelMap build_voxel_map(const PointCloud& cloud, float resolution, int threads) {
  const float inv = 1.0f / resolution;
  std::vector<uint64_t> keys(cloud.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < int64_t(cloud.size()); ++i) keys[i] = voxel_key(cloud.points[i], inv);
  const std::vector<KeyedIndex> sorted = sort_by_voxel(keys, threads);
  const std::vector<uint32_t> runs = voxel_runs(sorted);
  const int64_t n = int64_t(runs.size()) - 1;

  GaussianVoxelMap map;
  map.resolution = resolution;
  map.keys.resize(n);
  map.means.resize(n);
  map.covariances.resize(n);
  map.counts.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t v = 0; v < n; ++v) {
    Vec3d sum{0, 0, 0};
    Sym3d cov{0, 0, 0, 0, 0, 0};
    for (uint32_t j = runs[v]; j < runs[v + 1]; ++j) {
      const uint32_t i = sorted[j].index;
      sum = sum + cast_v3<double>(cloud.points[i]);
      cov = cov + cast_sym<double>(cloud.covariances[i]);
    }
    const uint32_t count = runs[v + 1] - runs[v];
    const double w = 1.0 / count;
    map.keys[v] = sorted[runs[v]].key;
    map.means[v] = cast_v3<float>(w * sum);
    map.covariances[v] = cast_sym<float>(scaled(cov, w));
    map.counts[v] = count;
  }
  map.index.reserve(n);
  for (int64_t v = 0; v < n; ++v) map.index.emplace(map.keys[v], uint32_t(v));
  return map;
}

}  // namespace canyon::cpu
