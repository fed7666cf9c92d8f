#pragma once
// Points grouped by voxel (or grid cell) on the device: (key, index) pairs sorted by a stable radix sort, so
// equal keys keep ascending indices, each run of equal keys is one voxel in point order, and voxels come
// in key order, the order the CPU backend gives them too. Invalid keys (~0) sort last.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/math/voxel_key.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

// The sort key of a voxel. voxel_key itself spans 63 bits, eight radix passes; when every point is known
// to lie within `radius` of the origin (the range filter bounds each downsampled cloud), the coordinates
// are packed into the few bits that extent needs, in the same (x, y, z) order, so the sort visits fewer
// digits and orders voxels exactly as voxel_key does. Dropped points keep kInvalidVoxelKey and sort last.
struct SortKeys {
  int bits = 0;        // per axis; 0: the key is voxel_key
  int32_t offset = 0;  // added to each coordinate in the packed key

  CANYON_HD uint64_t operator()(VoxelCoord c) const {
    if (bits == 0) return voxel_key(c);
    return (uint64_t(c.x + offset) << (2 * bits)) | (uint64_t(c.y + offset) << bits) | uint64_t(c.z + offset);
  }
  // The key bits the sort must look at (kInvalidVoxelKey is all ones there too, so it stays last).
  int end_bit() const { return bits == 0 ? 64 : 3 * bits + 1; }
};

// radius bounds |p| of every point that gets a key; INFINITY (unknown) gives voxel_key itself.
SortKeys sort_keys_for(float radius, float inv_cell);

struct KeyedIndices {
  DeviceBuffer<uint64_t> keys;
  DeviceBuffer<uint32_t> indices;
};

// Sorts the first n pairs by key bits [0, end_bit). The buffers are taken over; the result holds the
// sorted pairs. Up to 8192 pairs of packed keys (end_bit <= 32) sort in one block, more on the whole device.
KeyedIndices sort_by_key(const std::shared_ptr<DeviceContext>& ctx, KeyedIndices pairs, std::size_t n, int end_bit);

// flags[i] = 1 where a run of equal valid keys starts in sorted keys[0, n), else 0.
void mark_runs(const std::shared_ptr<DeviceContext>& ctx, const uint64_t* keys, std::size_t n, uint32_t* flags);

// With flags from mark_runs and their exclusive_sum: starts[v] = where the v-th run starts, and
// starts[count] = where the last run ends (invalid keys sort behind every run). n + 1 entries. A kernel that
// reduces a run then knows its end without walking the keys.
void run_starts(const std::shared_ptr<DeviceContext>& ctx, const uint64_t* keys, const uint32_t* flags,
                const uint32_t* run_ids, std::size_t n, uint32_t* starts);

// out[i] = in[0] + ... + in[i - 1].
void exclusive_sum(const std::shared_ptr<DeviceContext>& ctx, const uint32_t* in, uint32_t* out, std::size_t n);

}  // namespace canyon::cuda
