#pragma once
// Points grouped by voxel: the occupied voxels in key order (the order every backend shares) and, for
// each point, the rank of its voxel. A hash pass over the points and a sort of the (far fewer) voxels is
// several times cheaper than sorting the points themselves.
//
// With several threads the keys are cut into ranges at quantiles of a sample, one range a thread: each
// hashes and sorts its own voxels, and the ranges' voxels follow one another in key order. The grouping is
// the same for any thread count, and so are sums made by accumulate_by_voxel, which adds each voxel's points
// in point order as a single pass would.
//
// Its buffers (VoxelScratch) stay with the calling thread from call to call, so grouping a frame's scan asks
// the heap for nothing once scans stop growing. Downsampling and voxel maps keep one each: their point counts
// differ tenfold, and a hash table sized for the larger would slow the smaller. Each hands its parallel loops a
// reference from a function: inside an OpenMP region, a thread_local's own name means each worker's copy.
#include <cstdint>
#include <utility>
#include <vector>

#include <omp.h>
#include <tsl/robin_map.h>

#include "core/math/vec.hpp"
#include "core/math/voxel_key.hpp"

namespace canyon::cpu {

constexpr uint32_t kNoVoxel = ~uint32_t(0);

struct VoxelGrouping {
  std::vector<uint64_t> keys;      // occupied voxels, ascending
  std::vector<uint32_t> voxel_of;  // per point: index into keys, or kNoVoxel for kInvalidVoxelKey
};

// One key range's hash table and voxels.
struct VoxelRange {
  uint64_t first = 0, last = 0;  // keys in [first, last)
  tsl::robin_map<uint64_t, uint32_t, VoxelKeyHash> slot_of;
  std::vector<std::pair<uint64_t, uint32_t>> slots;  // (key, slot) in order of first appearance
  std::vector<uint32_t> rank;                        // per slot: the voxel's index in the grouping
  std::vector<std::pair<uint64_t, uint32_t>> sort_scratch;
};

// What downsampling and voxel maps compute per point and per voxel on their way to the result.
struct VoxelScratch {
  std::vector<uint64_t> keys;  // per point
  VoxelGrouping grouping;
  std::vector<Vec3d> sums;     // per voxel
  std::vector<Sym3d> moments;  // per voxel: covariance sums (VGICP) or scatter (NDT)
  std::vector<uint32_t> counts;
  std::vector<double> time_sums;  // per voxel, downsampling a sweep with point times
  // group_by_voxel's own
  std::vector<uint64_t> sample;
  std::vector<VoxelRange> ranges;
  std::vector<uint32_t> offsets;
};

// Groups s.keys into s.grouping on up to `threads` threads.
void group_by_voxel(VoxelScratch& s, int threads);

// Calls add(segment, point, voxel) for every grouped point, the points numbered across `segments` consecutive
// segments (segment_ends[s]: where segment s ends), each voxel's points in point order, voxels split among the
// threads in contiguous blocks: per-voxel sums come out bit for bit as a serial pass makes them.
template <typename Add>
void accumulate_by_voxel(const VoxelGrouping& g, const std::size_t* segment_ends, std::size_t segments, int threads,
                         Add add) {
  const uint64_t voxels = g.keys.size();
  const int parts = threads > 1 && g.voxel_of.size() >= 16384 ? threads : 1;
#pragma omp parallel num_threads(parts)
  {
    const uint64_t t = uint64_t(omp_get_thread_num()), teams = uint64_t(omp_get_num_threads());
    const uint32_t lo = uint32_t(voxels * t / teams), hi = uint32_t(voxels * (t + 1) / teams);
    std::size_t first = 0;
    for (std::size_t segment = 0; segment < segments; ++segment) {
      const std::size_t end = segment_ends[segment];
      for (std::size_t i = first; i < end; ++i) {
        const uint32_t v = g.voxel_of[i];
        if (v >= lo && v < hi) add(segment, i - first, v);
      }
      first = end;
    }
  }
}

// One cloud, one segment: add(point, voxel).
template <typename Add>
void accumulate_by_voxel(const VoxelGrouping& g, int threads, Add add) {
  const std::size_t end = g.voxel_of.size();
  accumulate_by_voxel(g, &end, 1, threads, [&](std::size_t, std::size_t i, uint32_t v) { add(int64_t(i), v); });
}

}  // namespace canyon::cpu
