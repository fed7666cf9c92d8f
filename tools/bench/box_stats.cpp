#include "tools/bench/box_stats.hpp"

#include "core/eval/statistics.hpp"

namespace canyon::bench {

BoxStats box_stats(const std::vector<double>& sample) {
  const eval::TukeyOutliers tukey = eval::tukey_outliers(sample);
  BoxStats b;
  b.q1 = tukey.q1;
  b.q3 = tukey.q3;
  b.median = eval::median(sample);
  b.threshold = tukey.threshold;
  b.outliers = tukey.count();
  const double low_fence = b.q1 - 1.5 * (b.q3 - b.q1);
  // Whiskers start at the box and reach out to the furthest sample inside the fences.
  b.whisker_low = b.q1;
  b.whisker_high = b.q3;
  for (double v : sample) {
    if (v >= low_fence && v < b.whisker_low) b.whisker_low = v;
    if (v <= b.threshold && v > b.whisker_high) b.whisker_high = v;
  }
  for (double v : sample) {
    if (v < b.whisker_low || v > b.whisker_high) b.fliers.push_back(v);
  }
  return b;
}

nlohmann::json to_json(const BoxStats& b) {
  return {{"q1", b.q1},
          {"median", b.median},
          {"q3", b.q3},
          {"whisker_low", b.whisker_low},
          {"whisker_high", b.whisker_high},
          {"threshold", b.threshold},
          {"fliers", b.fliers},
          {"outliers", b.outliers}};
}

}  // namespace canyon::bench
