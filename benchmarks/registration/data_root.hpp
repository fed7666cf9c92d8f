#pragma once
// Where the benchmarks find the real scans.
#include <cstdlib>
#include <filesystem>

namespace canyon::bench {

// argv[1], else $CANYON_DATA, else ../shared/data (the repository's neighbour, as bench_real_pair uses).
inline std::filesystem::path data_root(int argc, char** argv) {
  if (argc > 1) return argv[1];
  const char* env = std::getenv("CANYON_DATA");
  return env && *env ? env : "../shared/data";
}

}  // namespace canyon::bench
