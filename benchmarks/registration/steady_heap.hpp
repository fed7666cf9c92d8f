#pragma once
// The engines allocate and free megabytes per frame. Whether glibc then returns the top of the heap to the
// kernel, to fault it in again on the next frame, depends on the process's allocation history (which
// configurations ran before, which scans are held) rather than on the engine; measured here, it adds up to
// 6 ms to the real pair's 14 ms step and 10 ms to a KITTI frame. The benchmarks keep freed memory instead,
// so that a configuration's time does not depend on what ran before it.
#include <malloc.h>

namespace canyon::bench {

inline void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: blocks below it come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and the heap is not given back
}

}  // namespace canyon::bench
