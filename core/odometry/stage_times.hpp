#pragma once
// Per-frame processing time by stage, in milliseconds from a monotonic clock. Every method maps its work
// onto this one vocabulary so that tables compare like with like:
//   preprocess (range filter, deskew, downsampling), features (covariances, or a method's own features),
//   map (the target structure for the next frame), optimize (registration), mapping (scan-to-model
//   keyframes and local map), total (the whole frame).
#include <array>
#include <chrono>

namespace canyon {

struct StageTimes {
  double preprocess = 0, features = 0, map = 0, optimize = 0, mapping = 0, total = 0;
};

inline constexpr std::array<const char*, 6> kStageNames = {"preprocess", "features", "map",
                                                           "optimize",   "mapping",  "total"};

inline double stage_value(const StageTimes& t, int i) {
  const double v[6] = {t.preprocess, t.features, t.map, t.optimize, t.mapping, t.total};
  return v[i];
}

// Milliseconds since construction or the last lap().
class Stopwatch {
 public:
  Stopwatch() : last_(std::chrono::steady_clock::now()) {}
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_;
};

}  // namespace canyon
