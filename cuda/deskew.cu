#include "cuda/deskew.hpp"

#include "cuda/check.hpp"
#include "cuda/launch.hpp"

namespace canyon::cuda {
namespace {

__global__ void deskew_kernel(const Vec3f* points, const Sym3f* covariances, const float* times, uint32_t n,
                              const Rigidf* table, DeskewWindow window, Vec3f* out_points, Sym3f* out_covariances) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  out_points[i] = deskew_point(table, window, times[i], points[i]);
  if (covariances) out_covariances[i] = deskew_covariance(table, window, times[i], covariances[i]);
}

}  // namespace

void deskew_points(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, const Sym3f* covariances,
                   const float* times, std::size_t n, const Rigidf* table, const DeskewWindow& window,
                   Vec3f* out_points, Sym3f* out_covariances) {
  if (n == 0) return;
  constexpr std::size_t kTableBytes = (kDeskewSteps + 1) * sizeof(Rigidf);
  DeviceBuffer<Rigidf> device_table(ctx, kDeskewSteps + 1, "the deskew table");
  // From pageable memory the driver stages the 49 KB itself and returns at once; the context's pinned
  // staging buffer would first wait for the sweep's own upload to leave it.
  CANYON_CUDA_CHECK(cudaMemcpyAsync(device_table.data(), table, kTableBytes, cudaMemcpyHostToDevice, ctx->stream()));
  deskew_kernel<<<blocks_for(n), kThreads, 0, ctx->stream()>>>(points, covariances, times, uint32_t(n),
                                                                device_table.data(), window, out_points,
                                                                out_covariances);
  CANYON_CUDA_CHECK_LAUNCH("deskew_kernel");
}

}  // namespace canyon::cuda
