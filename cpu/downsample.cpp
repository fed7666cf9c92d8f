#include "cpu/downsample.hpp"

#include "core/math/voxel_key.hpp"
#include "cpu/group_by_voxel.hpp"

namespace canyon::cpu {
namespace {

VoxelScratch& downsample_scratch() {
  thread_local VoxelScratch scratch;
  return scratch;
}

}  // namespace

PointCloud downsample(const PointCloud& cloud, const DownsampleParams& params, int threads) {
  const float min_sq = params.min_range * params.min_range;
  const float max_sq = params.max_range * params.max_range;
  const int64_t n = int64_t(cloud.size());
  PointCloud out;
  const bool times = cloud.has_time();
  if (params.leaf <= 0.0f) {
    for (int64_t i = 0; i < n; ++i) {
      const float r2 = squared_norm(cloud.points[i]);
      if (!(r2 > min_sq && r2 <= max_sq)) continue;
      out.points.push_back(cloud.points[i]);
      if (times) out.time.push_back(cloud.time[i]);
    }
    return out;
  }
  const float inv = 1.0f / params.leaf;
  VoxelScratch& s = downsample_scratch();
  std::vector<uint64_t>& keys = s.keys;
  VoxelGrouping& g = s.grouping;
  std::vector<Vec3d>& sums = s.sums;
  std::vector<uint32_t>& counts = s.counts;
  keys.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t i = 0; i < n; ++i) {
    const Vec3f p = cloud.points[i];
    const float r2 = squared_norm(p);
    keys[i] = (r2 > min_sq && r2 <= max_sq) ? voxel_key(p, inv) : kInvalidVoxelKey;
  }
  group_by_voxel(s, threads);
  // Sums in point order, whatever the thread count.
  sums.assign(g.keys.size(), Vec3d{0, 0, 0});
  counts.assign(g.keys.size(), 0);
  std::vector<double>& time_sums = s.time_sums;
  time_sums.assign(times ? g.keys.size() : 0, 0.0);
  accumulate_by_voxel(g, threads, [&](int64_t i, uint32_t v) {
    sums[v] = sums[v] + cast_v3<double>(cloud.points[i]);
    if (times) time_sums[v] += double(cloud.time[i]);
    ++counts[v];
  });
  out.points.resize(g.keys.size());
  for (std::size_t v = 0; v < g.keys.size(); ++v) out.points[v] = cast_v3<float>((1.0 / counts[v]) * sums[v]);
  if (times) {
    out.time.resize(g.keys.size());
    for (std::size_t v = 0; v < g.keys.size(); ++v) out.time[v] = float(time_sums[v] / counts[v]);
  }
  return out;
}

}  // namespace canyon::cpu
