#include "cpu/linearize.hpp"

#include "core/math/gicp_factor.hpp"
#include "core/math/ndt_factor.hpp"
#include "core/math/voxel_key.hpp"
#include "core/types/error.hpp"
#include "cpu/fixed_chunk_reduce.hpp"

namespace canyon::cpu {
namespace {

// Every source point against its nearest target point within max_distance.
template <typename Factor>
LinearSystem6 linearize_nearest(const CpuKdTreeTarget& target, const PointCloud& source, const Rigidf& T,
                                float max_distance, int threads, Factor factor) {
  const float max_sq = max_distance * max_distance;
  return fixed_chunk_reduce(int64_t(source.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    uint32_t j;
    float d2;
    if (target.tree->nearest(apply(T, source.points[i]), max_sq, j, d2)) factor(i, j, acc);
  });
}

// Every source point against the voxels `search` visits around it (and, with a distance bound, whose means
// lie within it). prepare(i, moved) computes what point i brings to all its voxels; add(point, v, acc) adds
// one pair.
template <typename Prepare, typename Add>
LinearSystem6 linearize_voxels(const GaussianVoxelMap& map, const PointCloud& source, const Rigidf& T,
                               const VoxelSearch& search, int threads, Prepare prepare, Add add) {
  const float inv = 1.0f / map.resolution;
  return fixed_chunk_reduce(int64_t(source.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    const Vec3f moved = apply(T, source.points[i]);
    const VoxelCoord c = voxel_coord(moved, inv);
    bool prepared = false;
    decltype(prepare(i, moved)) point{};
    for (int o = 0; o < search.offsets.count; ++o) {
      const int64_t v = map.find(voxel_key(c + search.offsets.offset[o]));
      if (v < 0 || !(squared_norm(moved - map.means[v]) <= search.max_squared_distance)) continue;
      if (!prepared) point = prepare(i, moved), prepared = true;
      add(point, uint32_t(v), acc);
    }
  });
}

void require_covariances(bool present, const char* what) {
  if (!present) throw BackendError(std::string("cpu backend: ") + what);
}

}  // namespace

LinearSystem6 linearize(const BackendTarget& target, const PointCloud& source, const Rigidf& T,
                        const CorrespondenceParams& params, int threads) {
  const RobustKernel kernel = params.kernel;
  if (const auto* kd = dynamic_cast<const CpuKdTreeTarget*>(&target)) {
    const PointCloud& t = *kd->cloud;
    if (params.factor == FactorKind::kGicp) {
      require_covariances(source.has_covariances() && t.has_covariances(), "G-ICP needs source and target covariances");
      return linearize_nearest(*kd, source, T, params.max_distance, threads, [&](int64_t i, uint32_t j, LinearSystem6& acc) {
        accumulate_gicp_factor(T, source.points[i], source.covariances[i], t.points[j], t.covariances[j], kernel, acc);
      });
    }
    if (params.factor == FactorKind::kPointToPoint) {
      return linearize_nearest(*kd, source, T, params.max_distance, threads, [&](int64_t i, uint32_t j, LinearSystem6& acc) {
        accumulate_point_to_point_factor(T, source.points[i], t.points[j], kernel, acc);
      });
    }
  }
  if (const auto* vm = dynamic_cast<const CpuVoxelMapTarget*>(&target)) {
    const GaussianVoxelMap& m = vm->map;
    const VoxelSearch search = voxel_search(params, m.resolution);
    if (params.factor == FactorKind::kGicp && !vm->ndt) {
      require_covariances(source.has_covariances(), "VGICP needs source covariances");
      const auto prepare = [](int64_t i, Vec3f) { return i; };
      return linearize_voxels(m, source, T, search, threads, prepare, [&](int64_t i, uint32_t v, LinearSystem6& acc) {
        accumulate_gicp_factor(T, source.points[i], source.covariances[i], m.means[v], m.covariances[v], kernel, acc);
      });
    }
    if (params.factor == FactorKind::kNdt && vm->ndt) {
      struct Point {
        Vec3f moved;
        NdtPointDerivatives derivatives;
      };
      const bool hessian = params.ndt_hessian;
      const auto prepare = [&](int64_t i, Vec3f moved) {
        return Point{moved, ndt_point_derivatives(params.ndt_derivatives, source.points[i], hessian)};
      };
      return linearize_voxels(m, source, T, search, threads, prepare, [&](const Point& p, uint32_t v, LinearSystem6& acc) {
        accumulate_ndt_factor(p.moved, p.derivatives, m.means[v], m.covariances[v], params.ndt_constants, hessian, acc);
      });
    }
  }
  throw BackendError("cpu backend: no kernel pairs this factor with this target (or the target is another backend's)");
}

}  // namespace canyon::cpu
