#include "cuda/voxel_map.hpp"

#include "core/math/voxel_key.hpp"
#include "cuda/check.hpp"
#include "cuda/launch.hpp"
#include "cuda/sort_by_voxel.hpp"

namespace canyon::cuda {
namespace {

__global__ void voxel_map_keys(const Vec3f* points, uint32_t n, float inv_resolution, SortKeys sort_keys,
                               uint64_t* keys, uint32_t* indices) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keys[i] = sort_keys(voxel_coord(points[i], inv_resolution));
  indices[i] = i;
}

// One thread per voxel (runs are in point order, and starts from run_starts). Without covariances the voxel
// gets NDT's statistics of its points.
__global__ void reduce_voxels(const uint32_t* starts, const uint32_t* indices, const uint32_t* heads,
                              const uint32_t* voxel_ids, uint32_t n, const Vec3f* points, const Sym3f* covariances,
                              float inv_resolution, NdtVoxelParams ndt, uint64_t* out_keys, Vec3f* means,
                              Sym3f* out_covariances, uint32_t* counts, CellSlot* slots, uint32_t mask,
                              uint32_t* voxel_count) {
  const uint32_t v = blockIdx.x * blockDim.x + threadIdx.x;
  const uint32_t voxels = voxel_ids[n - 1] + heads[n - 1];
  if (v == 0) *voxel_count = voxels;
  if (v >= voxels) return;
  const uint32_t begin = starts[v], end = starts[v + 1];
  Vec3d sum{0, 0, 0};
  Sym3d cov{0, 0, 0, 0, 0, 0};
#pragma unroll 4
  for (uint32_t j = begin; j < end; ++j) {
    const uint32_t s = indices[j];
    sum = sum + cast_v3<double>(points[s]);
    if (covariances) {
      cov = cov + cast_sym<double>(covariances[s]);
    } else {
      add_outer_product(cov, points[s]);
    }
  }
  const uint32_t count = end - begin;
  const uint64_t voxel = voxel_key(points[indices[begin]], inv_resolution);
  out_keys[v] = voxel;
  counts[v] = count;
  if (covariances) {
    const double w = 1.0 / count;
    means[v] = cast_v3<float>(w * sum);
    out_covariances[v] = cast_sym<float>(scaled(cov, w));
  } else if (!ndt_voxel_distribution(sum, cov, count, ndt, means[v], out_covariances[v])) {
    return;  // kept in the arrays, out of the table: the score skips it
  }
  insert_run(slots, mask, voxel, CellRun{v, count});
}

}  // namespace

VoxelMapBuffers build_voxel_map(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points,
                                const Sym3f* covariances, std::size_t n, float radius, float resolution,
                                const NdtVoxelParams& ndt) {
  const cudaStream_t stream = ctx->stream();
  VoxelMapBuffers map;
  map.resolution = resolution;
  map.keys = DeviceBuffer<uint64_t>(ctx, n, "the voxel map's keys");
  map.means = DeviceBuffer<Vec3f>(ctx, n, "the voxel map's means");
  map.covariances = DeviceBuffer<Sym3f>(ctx, n, "the voxel map's covariances");
  map.counts = DeviceBuffer<uint32_t>(ctx, n, "the voxel map's counts");
  const uint32_t slots = cell_table_slots(n);
  map.mask = slots - 1;
  map.slots = DeviceBuffer<CellSlot>(ctx, slots, "the voxel map's table");
  map.voxel_count = DeviceBuffer<uint32_t>(ctx, 1, "the voxel map's size");
  CANYON_CUDA_CHECK(cudaMemsetAsync(map.slots.data(), 0xff, map.slots.bytes(), stream));
  CANYON_CUDA_CHECK(cudaMemsetAsync(map.voxel_count.data(), 0, sizeof(uint32_t), stream));
  if (n == 0) return map;

  KeyedIndices pairs{DeviceBuffer<uint64_t>(ctx, n, "the voxel map's sort keys"),
                     DeviceBuffer<uint32_t>(ctx, n, "the voxel map's sort indices")};
  const float inv_resolution = 1.0f / resolution;
  const SortKeys sort_keys = sort_keys_for(radius, inv_resolution);
  voxel_map_keys<<<blocks_for(n), kThreads, 0, stream>>>(points, uint32_t(n), inv_resolution, sort_keys,
                                                         pairs.keys.data(), pairs.indices.data());
  CANYON_CUDA_CHECK_LAUNCH("voxel_map_keys");
  pairs = sort_by_key(ctx, std::move(pairs), n, sort_keys.end_bit());
  DeviceBuffer<uint32_t> heads(ctx, n, "the voxel map's run heads");
  DeviceBuffer<uint32_t> voxel_ids(ctx, n, "the voxel map's voxel ids");
  mark_runs(ctx, pairs.keys.data(), n, heads.data());
  exclusive_sum(ctx, heads.data(), voxel_ids.data(), n);
  DeviceBuffer<uint32_t> starts(ctx, n + 1, "the voxel map's run starts");
  run_starts(ctx, pairs.keys.data(), heads.data(), voxel_ids.data(), n, starts.data());
  // The voxel count is known on the device only: a thread per point bounds it.
  reduce_voxels<<<blocks_for(n), kThreads, 0, stream>>>(
      starts.data(), pairs.indices.data(), heads.data(), voxel_ids.data(), uint32_t(n), points, covariances,
      inv_resolution, ndt, map.keys.data(), map.means.data(), map.covariances.data(), map.counts.data(), map.slots.data(), map.mask,
      map.voxel_count.data());
  CANYON_CUDA_CHECK_LAUNCH("reduce_voxels");
  return map;
}

}  // namespace canyon::cuda
