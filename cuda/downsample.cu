#include "cuda/downsample.hpp"

#include "core/math/voxel_key.hpp"
#include "cuda/check.hpp"
#include "cuda/launch.hpp"
#include "cuda/sort_by_voxel.hpp"

namespace canyon::cuda {
namespace {

__device__ bool in_range(Vec3f p, float min_sq, float max_sq) {
  const float r2 = squared_norm(p);
  return r2 > min_sq && r2 <= max_sq;
}

__global__ void range_filter_keys(const Vec3f* points, uint32_t n, float min_sq, float max_sq, float inv_leaf,
                                  SortKeys sort_keys, uint64_t* keys, uint32_t* indices) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const Vec3f p = points[i];
  keys[i] = in_range(p, min_sq, max_sq) ? sort_keys(voxel_coord(p, inv_leaf)) : kInvalidVoxelKey;
  indices[i] = i;
}

// One thread per voxel: the run is in point order, so the double sums add the points (and a sweep's point
// times) in the order the CPU backend adds them. Knowing where the run ends, a thread's loads do not wait
// on the key comparisons of a walk along the run.
__global__ void voxel_centroids(const uint32_t* starts, const uint32_t* indices, const uint32_t* heads,
                                const uint32_t* voxel_ids, uint32_t n, const Vec3f* points, const float* times,
                                Vec3f* centroids, float* mean_times, HostScalars* host) {
  const uint32_t v = blockIdx.x * blockDim.x + threadIdx.x;
  const uint32_t count = voxel_ids[n - 1] + heads[n - 1];
  if (v == 0) host->count = count;
  if (v >= count) return;
  const uint32_t begin = starts[v], end = starts[v + 1];
  Vec3d sum{0, 0, 0};
  double time_sum = 0.0;
#pragma unroll 4
  for (uint32_t j = begin; j < end; ++j) {
    sum = sum + cast_v3<double>(points[indices[j]]);
    if (times) time_sum += double(times[indices[j]]);
  }
  centroids[v] = cast_v3<float>((1.0 / (end - begin)) * sum);
  if (times) mean_times[v] = float(time_sum / double(end - begin));
}

__global__ void mark_in_range(const Vec3f* points, uint32_t n, float min_sq, float max_sq, uint32_t* keep) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keep[i] = in_range(points[i], min_sq, max_sq) ? 1u : 0u;
}

__global__ void compact_in_range(const Vec3f* points, const float* times, const uint32_t* keep, const uint32_t* slots,
                                 uint32_t n, Vec3f* out, float* out_times, HostScalars* host) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (i == n - 1) host->count = slots[i] + keep[i];
  if (!keep[i]) return;
  out[slots[i]] = points[i];
  if (times) out_times[slots[i]] = times[i];
}

}  // namespace

DownsampledPoints downsample(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, const float* times,
                             std::size_t n, const DownsampleParams& params) {
  DownsampledPoints out;
  if (n == 0) return out;
  const float min_sq = params.min_range * params.min_range;
  const float max_sq = params.max_range * params.max_range;
  const cudaStream_t stream = ctx->stream();
  const uint32_t count = uint32_t(n);
  out.points = DeviceBuffer<Vec3f>(ctx, n, "the downsampled points");
  if (times) out.times = DeviceBuffer<float>(ctx, n, "the downsampled point times");
  DeviceBuffer<uint32_t> flags(ctx, n, "the downsampling flags");
  DeviceBuffer<uint32_t> slots(ctx, n, "the downsampling output slots");

  if (params.leaf <= 0.0f) {
    mark_in_range<<<blocks_for(n), kThreads, 0, stream>>>(points, count, min_sq, max_sq, flags.data());
    CANYON_CUDA_CHECK_LAUNCH("mark_in_range");
    exclusive_sum(ctx, flags.data(), slots.data(), n);
    compact_in_range<<<blocks_for(n), kThreads, 0, stream>>>(points, times, flags.data(), slots.data(), count,
                                                             out.points.data(), out.times.data(),
                                                             ctx->device_scalars());
    CANYON_CUDA_CHECK_LAUNCH("compact_in_range");
  } else {
    KeyedIndices pairs{DeviceBuffer<uint64_t>(ctx, n, "the voxel keys"),
                       DeviceBuffer<uint32_t>(ctx, n, "the voxel sort's indices")};
    const float inv_leaf = 1.0f / params.leaf;
    const SortKeys sort_keys = sort_keys_for(params.max_range, inv_leaf);
    range_filter_keys<<<blocks_for(n), kThreads, 0, stream>>>(points, count, min_sq, max_sq, inv_leaf, sort_keys,
                                                              pairs.keys.data(), pairs.indices.data());
    CANYON_CUDA_CHECK_LAUNCH("range_filter_keys");
    pairs = sort_by_key(ctx, std::move(pairs), n, sort_keys.end_bit());
    mark_runs(ctx, pairs.keys.data(), n, flags.data());
    exclusive_sum(ctx, flags.data(), slots.data(), n);
    DeviceBuffer<uint32_t> starts(ctx, n + 1, "the voxel run starts");
    run_starts(ctx, pairs.keys.data(), flags.data(), slots.data(), n, starts.data());
    // The voxel count is known on the device only: a thread per point bounds it.
    voxel_centroids<<<blocks_for(n), kThreads, 0, stream>>>(starts.data(), pairs.indices.data(), flags.data(),
                                                            slots.data(), count, points, times, out.points.data(),
                                                            out.times.data(), ctx->device_scalars());
    CANYON_CUDA_CHECK_LAUNCH("voxel_centroids");
  }
  ctx->synchronize();
  out.count = ctx->host_scalars().count;
  return out;
}

}  // namespace canyon::cuda
