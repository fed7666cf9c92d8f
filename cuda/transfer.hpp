#pragma once
// Host <-> device copies through the context's pinned staging buffers.
#include <cstddef>

#include "cuda/device_context.hpp"

namespace canyon::cuda {

// Returns once the host memory may be reused; the copy itself runs on in stream order.
void copy_to_device(DeviceContext& ctx, void* device_dst, const void* host_src, std::size_t bytes);
// Waits for the stream, then for the copy.
void copy_to_host(DeviceContext& ctx, void* host_dst, const void* device_src, std::size_t bytes);

}  // namespace canyon::cuda
