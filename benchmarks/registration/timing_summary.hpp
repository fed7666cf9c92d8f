#pragma once
// Median, mean and maximum of a set of per-frame times.
#include <algorithm>
#include <numeric>
#include <vector>

namespace canyon::bench {

struct TimingSummary {
  double median = 0, mean = 0, max = 0;
};

inline TimingSummary summarize(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, std::accumulate(v.begin(), v.end(), 0.0) / double(n), v.back()};
}

}  // namespace canyon::bench
