#include "cuda/linearize.hpp"

#include <climits>

#include "core/math/gicp_factor.hpp"
#include "core/math/ndt_factor.hpp"
#include "core/math/voxel_key.hpp"
#include "cuda/check.hpp"
#include "cuda/fixed_order_reduce.cuh"

namespace canyon::cuda {
namespace {

struct ReduceArgs {
  LinearSystem6* partials;
  unsigned* ticket;
  LinearSystem6* result;
};

__global__ void __launch_bounds__(kReduceThreads)
    linearize_nearest_kernel(GridArgs grid, const Vec3f* target_points, const Sym3f* target_covariances,
                             SourceView source, Rigidf T, float max_sq, RobustKernel kernel, ReduceArgs reduce) {
  LinearSystem6 acc;
  clear(acc);
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < source.size) {
    const Vec3f p = source.points[i];
    NearestNeighbor best;
    search_grid(grid_view(grid), apply(T, p), max_sq, INT_MAX, best);
    if (best.count == 1) {
      const uint32_t j = best.index;
      if (source.covariances) {
        accumulate_gicp_factor(T, p, source.covariances[i], target_points[j], target_covariances[j], kernel, acc);
      } else {
        accumulate_point_to_point_factor(T, p, target_points[j], kernel, acc);
      }
    }
  }
  reduce_to_host(acc, reduce.partials, reduce.ticket, reduce.result);
}

// The two factors a voxel map pairs with: prepare() computes once what source point i brings to all its
// voxels, add() adds one (point, voxel) pair.
struct GicpVoxelFactor {
  const Sym3f* source_covariances;
  RobustKernel kernel;
  Rigidf T;
  struct Point {
    Vec3f p;
    Sym3f covariance;
  };
  __device__ Point prepare(uint32_t i, Vec3f p, Vec3f) const { return Point{p, source_covariances[i]}; }
  __device__ void add(const Point& q, Vec3f mean, const Sym3f& cov, LinearSystem6& acc) const {
    accumulate_gicp_factor(T, q.p, q.covariance, mean, cov, kernel, acc);
  }
};

struct NdtVoxelFactor {
  EulerDerivatives derivatives;
  NdtScoreConstants constants;
  bool hessian;
  struct Point {
    Vec3f moved;
    NdtPointDerivatives derivatives;
  };
  __device__ Point prepare(uint32_t, Vec3f p, Vec3f moved) const {
    return Point{moved, ndt_point_derivatives(derivatives, p, hessian)};
  }
  __device__ void add(const Point& q, Vec3f mean, const Sym3f& inverse_cov, LinearSystem6& acc) const {
    accumulate_ndt_factor(q.moved, q.derivatives, mean, inverse_cov, constants, hessian, acc);
  }
};

template <typename Factor>
__global__ void __launch_bounds__(kReduceThreads)
    linearize_voxels_kernel(CellTableView cells, const Vec3f* means, const Sym3f* covariances, float inv_resolution,
                            SourceView source, Rigidf T, VoxelSearch search, Factor factor, ReduceArgs reduce) {
  LinearSystem6 acc;
  clear(acc);
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < source.size) {
    const Vec3f p = source.points[i];
    const Vec3f moved = apply(T, p);
    const VoxelCoord c = voxel_coord(moved, inv_resolution);
    bool prepared = false;
    typename Factor::Point point;
    for (int o = 0; o < search.offsets.count; ++o) {
      CellRun voxel;
      if (!find_run(cells, voxel_key(c + search.offsets.offset[o]), voxel)) continue;
      const Vec3f mean = means[voxel.start];
      if (!(squared_norm(moved - mean) <= search.max_squared_distance)) continue;
      if (!prepared) {
        point = factor.prepare(i, p, moved);
        prepared = true;
      }
      factor.add(point, mean, covariances[voxel.start], acc);
    }
  }
  reduce_to_host(acc, reduce.partials, reduce.ticket, reduce.result);
}

unsigned reduce_blocks(std::size_t n) { return unsigned((n + kReduceThreads - 1) / kReduceThreads); }

ReduceArgs reduce_args(DeviceContext& ctx, unsigned blocks) {
  return ReduceArgs{ctx.reduce_partials(blocks), ctx.reduce_ticket(), &ctx.device_scalars()->system};
}

LinearSystem6 finish(DeviceContext& ctx) {
  ctx.synchronize();
  return ctx.host_scalars().system;
}

LinearSystem6 empty_system() {
  LinearSystem6 s;
  clear(s);
  return s;
}

}  // namespace

LinearSystem6 linearize_nearest(const std::shared_ptr<DeviceContext>& ctx, const NeighborGrid& grid,
                                const Vec3f* target_points, const Sym3f* target_covariances, const SourceView& source,
                                const Rigidf& T, const CorrespondenceParams& params) {
  if (source.size == 0 || grid.points.size() == 0) return empty_system();
  const unsigned blocks = reduce_blocks(source.size);
  const float max_sq = params.max_distance * params.max_distance;
  linearize_nearest_kernel<<<blocks, kReduceThreads, 0, ctx->stream()>>>(
      grid_args(grid), target_points, target_covariances, source, T, max_sq, params.kernel,
      reduce_args(*ctx, blocks));
  CANYON_CUDA_CHECK_LAUNCH("linearize_nearest_kernel");
  return finish(*ctx);
}

LinearSystem6 linearize_voxels(const std::shared_ptr<DeviceContext>& ctx, const VoxelMapBuffers& map,
                               const SourceView& source, const Rigidf& T, const CorrespondenceParams& params) {
  if (source.size == 0) return empty_system();
  const unsigned blocks = reduce_blocks(source.size);
  const CellTableView cells{map.slots.data(), map.mask};
  const VoxelSearch search = voxel_search(params, map.resolution);
  if (params.factor == FactorKind::kNdt) {
    linearize_voxels_kernel<<<blocks, kReduceThreads, 0, ctx->stream()>>>(
        cells, map.means.data(), map.covariances.data(), 1.0f / map.resolution, source, T, search,
        NdtVoxelFactor{params.ndt_derivatives, params.ndt_constants, params.ndt_hessian}, reduce_args(*ctx, blocks));
  } else {
    linearize_voxels_kernel<<<blocks, kReduceThreads, 0, ctx->stream()>>>(
        cells, map.means.data(), map.covariances.data(), 1.0f / map.resolution, source, T, search,
        GicpVoxelFactor{source.covariances, params.kernel, T}, reduce_args(*ctx, blocks));
  }
  CANYON_CUDA_CHECK_LAUNCH("linearize_voxels_kernel");
  return finish(*ctx);
}

}  // namespace canyon::cuda
