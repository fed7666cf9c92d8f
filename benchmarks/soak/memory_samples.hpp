#pragma once
// What the soak records: the process's resident memory, read from /proc/self/statm, at regular frames, and a
// least-squares line through the samples after the warm-up.
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <vector>

namespace canyon::bench {

// Resident set size in MB (statm's second field is in pages); 0 where /proc is not there.
inline double resident_mb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0.0;
  unsigned long size = 0, resident = 0;
  const int read = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return read == 2 ? double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0.0;
}

struct MemorySample {
  std::size_t frame = 0;      // frames done
  double rss_mb = 0.0;
  double ms_per_frame = 0.0;  // odometry only, mean over the frames since the previous sample
  double device_mb = -1.0;    // the CUDA backend's pool in use; < 0 where not sampled
};

// The slope of rss_mb over frame for samples at or after `from`, in KB per 1000 frames.
inline double rss_slope_kb_per_1000(const std::vector<MemorySample>& samples, std::size_t from) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const MemorySample& s : samples) {
    if (s.frame < from) continue;
    const double x = double(s.frame), y = s.rss_mb * 1024.0;
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? 1000.0 * (n * sxy - sx * sy) / d : 0.0;
}

}  // namespace canyon::bench
