#pragma once
// Points grouped by voxel (or grid cell) on the device, as on the CPU (cpu/sort_by_voxel.hpp): (key, index)
// pairs sorted by a stable radix sort, so equal keys keep ascending indices, each run of equal keys is one
// voxel, and voxels come in key order. Invalid keys (~0) sort last.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

struct KeyedIndices {
  DeviceBuffer<uint64_t> keys;
  DeviceBuffer<uint32_t> indices;
};

// Sorts the first n pairs by key. The buffers are taken over; the result holds the sorted pairs.
KeyedIndices sort_by_key(const std::shared_ptr<DeviceContext>& ctx, KeyedIndices pairs, std::size_t n);

// flags[i] = 1 where a run of equal valid keys starts in sorted keys[0, n), else 0.
void mark_runs(const std::shared_ptr<DeviceContext>& ctx, const uint64_t* keys, std::size_t n, uint32_t* flags);

// out[i] = in[0] + ... + in[i - 1].
void exclusive_sum(const std::shared_ptr<DeviceContext>& ctx, const uint32_t* in, uint32_t* out, std::size_t n);

}  // namespace canyon::cuda
