#pragma once
// Host-side work of core's that splits into independent tasks (the rings of a scan, blocks of its points, the
// parts of a k-d tree), on as many threads as the backend grants (Backend::host_threads()). Each task writes
// only its own outputs, so no result depends on the thread count.
#include <cstddef>
#include <functional>

namespace canyon {

// task(i) once for each i in [0, n), on up to `threads` threads. When tasks throw, the exception of the lowest
// index is rethrown after every task has run, so the error does not depend on the thread count either.
void run_tasks(std::size_t n, int threads, const std::function<void(std::size_t)>& task);

// [begin, end) of block b when [0, n) is cut into `blocks` contiguous blocks of nearly equal length.
struct Block {
  std::size_t begin, end;
};
inline Block block(std::size_t n, std::size_t blocks, std::size_t b) { return {n * b / blocks, n * (b + 1) / blocks}; }

// How many blocks n points are cut into for `threads` threads: one on one thread; else a few a thread (uneven
// blocks even out) of at least min_points each.
inline std::size_t block_count(std::size_t n, int threads, std::size_t min_points) {
  if (threads <= 1) return 1;
  const std::size_t most = 4 * std::size_t(threads), fit = n / min_points;
  return fit < 1 ? 1 : fit < most ? fit : most;
}

}  // namespace canyon
