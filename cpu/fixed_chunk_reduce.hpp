#pragma once
// A sum over points that gives the same bits for any thread count: points are cut into chunks whose
// boundaries depend only on the point count, each chunk is summed in order, and the chunk sums are added
// in chunk order. The chunk sums are the calling thread's scratch, kept from call to call.
#include <cstdint>
#include <vector>

#include "core/math/linear_system.hpp"

namespace canyon::cpu {

constexpr int64_t kReduceChunk = 256;

// per_point(i, acc) adds point i's contribution to acc.
template <typename PerPoint>
LinearSystem6 fixed_chunk_reduce(int64_t n, int threads, PerPoint per_point) {
  const int64_t chunks = (n + kReduceChunk - 1) / kReduceChunk;
  // The calling thread's buffer, through a local reference: in the parallel loop, the thread_local's own name
  // would mean each worker's copy.
  thread_local std::vector<LinearSystem6> kept;
  std::vector<LinearSystem6>& partial = kept;
  partial.resize(chunks);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t c = 0; c < chunks; ++c) {
    LinearSystem6 acc;
    clear(acc);
    const int64_t end = (c + 1) * kReduceChunk < n ? (c + 1) * kReduceChunk : n;
    for (int64_t i = c * kReduceChunk; i < end; ++i) per_point(i, acc);
    partial[c] = acc;
  }
  LinearSystem6 total;
  clear(total);
  for (const auto& p : partial) add_to(total, p);
  return total;
}

}  // namespace canyon::cpu
