#pragma once
// Host <-> device copies through the context's pinned staging buffers.
#include <cstddef>
#include <initializer_list>

#include "cuda/device_context.hpp"

namespace canyon::cuda {

struct HostToDevice {
  void* device_dst;
  const void* host_src;
  std::size_t bytes;
};

// Returns once the host memory may be reused; the copy itself runs on in stream order.
void copy_to_device(DeviceContext& ctx, void* device_dst, const void* host_src, std::size_t bytes);
// Several arrays through the staging buffer at once: a second copy_to_device would first wait for the
// first one's transfer to free the buffer.
void copy_to_device(DeviceContext& ctx, std::initializer_list<HostToDevice> copies);
// Waits for the stream, then for the copy.
void copy_to_host(DeviceContext& ctx, void* host_dst, const void* device_src, std::size_t bytes);

}  // namespace canyon::cuda
