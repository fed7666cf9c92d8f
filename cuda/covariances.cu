#include "cuda/covariances.hpp"

#include "cuda/check.hpp"
#include "cuda/launch.hpp"

namespace canyon::cuda {
namespace {

__global__ void covariances_kernel(const Vec3f* points, uint32_t n, int k, const uint32_t* neighbors,
                                   CovarianceRegularization mode, Sym3f* out) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const uint32_t* row = neighbors + std::size_t(i) * k;
  out[i] = covariance_from_neighbors(points[i], k, [&](int j) { return points[row[j]]; }, mode);
}

}  // namespace

void covariances_from_knn(const std::shared_ptr<DeviceContext>& ctx, const Vec3f* points, std::size_t n, int k,
                          const uint32_t* neighbors, CovarianceRegularization mode, Sym3f* out) {
  if (n == 0) return;
  covariances_kernel<<<blocks_for(n), kThreads, 0, ctx->stream()>>>(points, uint32_t(n), k, neighbors, mode, out);
  CANYON_CUDA_CHECK_LAUNCH("covariances_kernel");
}

}  // namespace canyon::cuda
