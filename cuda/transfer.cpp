#include "cuda/transfer.hpp"

#include <algorithm>
#include <cstring>

#include "cuda/check.hpp"

namespace canyon::cuda {

void copy_to_device(DeviceContext& ctx, void* device_dst, const void* host_src, std::size_t bytes) {
  copy_to_device(ctx, {{device_dst, host_src, bytes}});
}

void copy_to_device(DeviceContext& ctx, std::initializer_list<HostToDevice> copies) {
  std::size_t total = 0;
  for (const auto& c : copies) total += c.bytes;
  if (total == 0) return;
  // In chunks, so the DMA of one chunk overlaps the host's copy of the next into pinned memory.
  constexpr std::size_t kChunk = std::size_t(256) << 10;
  auto* staging = static_cast<unsigned char*>(ctx.upload_staging(total));
  for (const auto& c : copies) {
    auto* dst = static_cast<unsigned char*>(c.device_dst);
    const auto* src = static_cast<const unsigned char*>(c.host_src);
    for (std::size_t offset = 0; offset < c.bytes; offset += kChunk) {
      const std::size_t len = std::min(kChunk, c.bytes - offset);
      std::memcpy(staging + offset, src + offset, len);
      CANYON_CUDA_CHECK(cudaMemcpyAsync(dst + offset, staging + offset, len, cudaMemcpyHostToDevice, ctx.stream()));
    }
    staging += c.bytes;
  }
  ctx.upload_enqueued();
}

void copy_to_host(DeviceContext& ctx, void* host_dst, const void* device_src, std::size_t bytes) {
  if (bytes == 0) return;
  void* staging = ctx.download_staging(bytes);
  CANYON_CUDA_CHECK(cudaMemcpyAsync(staging, device_src, bytes, cudaMemcpyDeviceToHost, ctx.stream()));
  ctx.synchronize();
  std::memcpy(host_dst, staging, bytes);
}

}  // namespace canyon::cuda
