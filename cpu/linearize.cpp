#include "cpu/linearize.hpp"

#include "core/math/gicp_factor.hpp"
#include "core/math/ndt_factor.hpp"
#include "core/math/voxel_key.hpp"
#include "core/types/error.hpp"
#include "cpu/fixed_chunk_reduce.hpp"
#include "cpu/isa.hpp"
#include "cpu/voxel_pairs.hpp"

namespace canyon::cpu {

#if defined(CANYON_CPU_AVX2_KERNELS)
namespace avx2 {
LinearSystem6 linearize_ndt(const GaussianVoxelMap& map, const PointCloud& source, const Rigidf& T,
                            const VoxelSearch& search, const CorrespondenceParams& params, int threads);
}  // namespace avx2
#endif

namespace {

#include "cpu/ndt_linearize.inl"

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

// Every source point against the voxels `search` visits around it (cpu/voxel_pairs.hpp).
template <typename Prepare, typename Add>
LinearSystem6 linearize_voxels(const GaussianVoxelMap& map, const PointCloud& source, const Rigidf& T,
                               const VoxelSearch& search, int threads, Prepare prepare, Add add) {
  const float inv = 1.0f / map.resolution;
  return fixed_chunk_reduce(int64_t(source.size()), threads, [&](int64_t i, LinearSystem6& acc) {
    add_voxel_pairs(map, inv, source, T, search, i, prepare, add, acc);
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
      // The one kernel whose AVX2 build pays (6-7% of NDT's optimisation; VGICP and G-ICP gain nothing).
#if defined(CANYON_CPU_AVX2_KERNELS)
      if (active_isa() == Isa::kAvx2) return avx2::linearize_ndt(m, source, T, search, params, threads);
#endif
      return linearize_ndt(m, source, T, search, params, threads);
    }
  }
  throw BackendError("cpu backend: no kernel pairs this factor with this target (or the target is another backend's)");
}

}  // namespace canyon::cpu
