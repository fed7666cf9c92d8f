#include "cpu/linearize.hpp"

#include "core/math/gicp_factor.hpp"
#include "core/math/voxel_key.hpp"
#include "cpu/fixed_chunk_reduce.hpp"

namespace canyon::cpu {

LinearSystem6 linearize(const CpuKdTreeTarget& target, const PointCloud& source, const Rigidf& T,
                        const CorrespondenceParams& params, int threads) {
  const float max_sq = params.max_distance * params.max_distance;
  const bool gicp = params.factor == FactorKind::kGicp;
  return fixed_chunk_reduce(int64_t(source.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    const Vec3f p = source.points[i];
    uint32_t j;
    float d2;
    if (!target.tree->nearest(apply(T, p), max_sq, j, d2)) return;
    if (gicp) {
      accumulate_gicp_factor(T, p, source.covariances[i], target.cloud->points[j], target.cloud->covariances[j],
                             params.kernel, acc);
    } else {
      accumulate_point_to_point_factor(T, p, target.cloud->points[j], params.kernel, acc);
    }
  });
}

LinearSystem6 linearize(const CpuVoxelMapTarget& target, const PointCloud& source, const Rigidf& T,
                        const CorrespondenceParams& params, int threads) {
  const GaussianVoxelMap& map = target.map;
  const float inv = 1.0f / map.resolution;
  const NeighborOffsets offsets = make_neighbor_offsets(params.neighbor_voxels);
  return fixed_chunk_reduce(int64_t(source.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    const Vec3f p = source.points[i];
    const VoxelCoord c = voxel_coord(apply(T, p), inv);
    for (int o = 0; o < offsets.count; ++o) {
      const int64_t v = map.find(voxel_key(c + offsets.offset[o]));
      if (v < 0) continue;
      accumulate_gicp_factor(T, p, source.covariances[i], map.means[v], map.covariances[v], params.kernel, acc);
    }
  });
}

}  // namespace canyon::cpu
