#pragma once
// The sum of every thread's LinearSystem6 with an order of additions fixed by the launch shape alone: a
// shuffle tree within each warp, the warps of a block in warp order, then the last block to finish adds
// the block sums in block order. No float atomics, so the bits are the same on every run.
#include "core/math/linear_system.hpp"

namespace canyon::cuda {

constexpr int kReduceThreads = 256;

__device__ inline void warp_sum(LinearSystem6& s) {
#pragma unroll
  for (int off = 16; off > 0; off >>= 1) {
#pragma unroll
    for (int f = 0; f < 21; ++f) s.H[f] += __shfl_down_sync(0xffffffffu, s.H[f], off);
#pragma unroll
    for (int f = 0; f < 6; ++f) s.b[f] += __shfl_down_sync(0xffffffffu, s.b[f], off);
    s.error += __shfl_down_sync(0xffffffffu, s.error, off);
    s.inliers += __shfl_down_sync(0xffffffffu, s.inliers, off);
  }
}

// Every thread of the block must call it; thread 0 ends with the block's sum.
__device__ inline void block_sum(LinearSystem6& s, LinearSystem6* warp_sums) {
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
  warp_sum(s);
  if (lane == 0) warp_sums[warp] = s;
  __syncthreads();
  if (warp == 0) {
    if (lane < kReduceThreads / 32) {
      s = warp_sums[lane];
    } else {
      clear(s);
    }
    warp_sum(s);
  }
}

// Reads a block partial through L2: it was written by another multiprocessor during this launch.
__device__ inline void add_partial(LinearSystem6& acc, const LinearSystem6* p) {
#pragma unroll
  for (int f = 0; f < 21; ++f) acc.H[f] += __ldcg(&p->H[f]);
#pragma unroll
  for (int f = 0; f < 6; ++f) acc.b[f] += __ldcg(&p->b[f]);
  acc.error += __ldcg(&p->error);
  acc.inliers += __ldcg(&p->inliers);
}

// Called by every thread of every block (blockDim.x == kReduceThreads) with its own contribution. The grand
// total lands in *result (mapped host memory) and the ticket is reset for the next launch.
__device__ inline void reduce_to_host(LinearSystem6 s, LinearSystem6* partials, unsigned* ticket,
                                      LinearSystem6* result) {
  __shared__ LinearSystem6 warp_sums[kReduceThreads / 32];
  __shared__ bool last;
  block_sum(s, warp_sums);
  if (threadIdx.x == 0) {
    partials[blockIdx.x] = s;
    __threadfence();
    last = atomicAdd(ticket, 1u) == gridDim.x - 1;
  }
  __syncthreads();
  if (!last) return;
  __threadfence();
  LinearSystem6 total;
  clear(total);
  for (unsigned b = threadIdx.x; b < gridDim.x; b += blockDim.x) add_partial(total, partials + b);
  __syncthreads();
  block_sum(total, warp_sums);
  if (threadIdx.x == 0) {
    *result = total;
    __threadfence_system();
    *ticket = 0;
  }
}

}  // namespace canyon::cuda
