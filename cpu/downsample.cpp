#include "cpu/downsample.hpp"

#include "core/math/voxel_key.hpp"
#include "cpu/sort_by_voxel.hpp"

namespace canyon::cpu {

PointCloud downsample(const PointCloud& cloud, const DownsampleParams& params, int threads) {
  const float min_sq = params.min_range * params.min_range;
  const float max_sq = params.max_range * params.max_range;
  const int64_t n = int64_t(cloud.size());
  PointCloud out;
  if (params.leaf <= 0.0f) {
    for (int64_t i = 0; i < n; ++i) {
      const float r2 = squared_norm(cloud.points[i]);
      if (r2 > min_sq && r2 <= max_sq) out.points.push_back(cloud.points[i]);
    }
    return out;
  }
  const float inv = 1.0f / params.leaf;
  std::vector<uint64_t> keys(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < n; ++i) {
    const Vec3f p = cloud.points[i];
    const float r2 = squared_norm(p);
    keys[i] = (r2 > min_sq && r2 <= max_sq) ? voxel_key(p, inv) : kInvalidVoxelKey;
  }
  const std::vector<KeyedIndex> sorted = sort_by_voxel(keys, threads);
  const std::vector<uint32_t> runs = voxel_runs(sorted);
  const int64_t voxels = int64_t(runs.size()) - 1;
  out.points.resize(voxels);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t v = 0; v < voxels; ++v) {
    Vec3d sum{0, 0, 0};
    for (uint32_t j = runs[v]; j < runs[v + 1]; ++j) sum = sum + cast_v3<double>(cloud.points[sorted[j].index]);
    out.points[v] = cast_v3<float>((1.0 / (runs[v + 1] - runs[v])) * sum);
  }
  return out;
}

}  // namespace canyon::cpu
