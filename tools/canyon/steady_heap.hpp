#pragma once
// A frame step allocates and frees megabytes. Whether glibc then returns the top of the heap to the kernel, to
// fault it in again on the next frame, depends on the process's allocation history rather than on the engine:
// measured, it adds up to 6 ms to the real pair's 14 ms step, 10 ms to a KITTI frame, and 5-10x to the
// downsampling of 0.4-1.3M-point scans (benchmarks/RESULTS.md). The canyon CLI and the benchmarks keep freed
// memory instead: the heap stays at its peak, which every frame reaches again anyway.
#include <malloc.h>

namespace canyon {

inline void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: blocks below it come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and the heap is not given back
}

}  // namespace canyon
