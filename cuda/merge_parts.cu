#include "cuda/merge_parts.hpp"

#include "cuda/check.hpp"
#include "cuda/launch.hpp"

namespace canyon::cuda {
namespace {

__global__ void transform_part(const Vec3f* points, const Sym3f* covariances, uint32_t n, Rigidf T,
                               Vec3f* out_points, Sym3f* out_covariances) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  out_points[i] = apply(T, points[i]);
  if (out_covariances) out_covariances[i] = rotate(T.R, covariances[i]);
}

}  // namespace

MergedCloud merge_parts(const std::shared_ptr<DeviceContext>& ctx, const std::vector<DevicePart>& parts,
                        bool with_covariances) {
  MergedCloud merged;
  for (const auto& part : parts) merged.size += part.size;
  merged.points = DeviceBuffer<Vec3f>(ctx, merged.size, "the target's points");
  if (with_covariances) merged.covariances = DeviceBuffer<Sym3f>(ctx, merged.size, "the target's covariances");
  std::size_t offset = 0;
  for (const auto& part : parts) {
    if (part.size > 0) {
      Sym3f* covariances = with_covariances ? merged.covariances.data() + offset : nullptr;
      transform_part<<<blocks_for(part.size), kThreads, 0, ctx->stream()>>>(
          part.points, part.covariances, uint32_t(part.size), part.T_target_part, merged.points.data() + offset,
          covariances);
      CANYON_CUDA_CHECK_LAUNCH("transform_part");
    }
    offset += part.size;
  }
  return merged;
}

}  // namespace canyon::cuda
