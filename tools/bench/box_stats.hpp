#pragma once
// The numbers of one Tukey boxplot (the benchmark paper's Fig. 7), computed here so that the figure draws
// exactly what summary.json records: quartiles from numpy's linear percentiles, whiskers to the furthest
// sample within 1.5 IQR of the box, and the samples beyond the whiskers. The paper's outliers are the
// samples above Q3 + 1.5 IQR.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

namespace canyon::bench {

struct BoxStats {
  double q1 = 0, median = 0, q3 = 0;
  double whisker_low = 0, whisker_high = 0;
  double threshold = 0;        // Q3 + 1.5 IQR
  std::vector<double> fliers;  // samples outside the whiskers, in sample order
  std::size_t outliers = 0;    // samples above the threshold
};

// Throws InputError on an empty sample.
BoxStats box_stats(const std::vector<double>& sample);

nlohmann::json to_json(const BoxStats& box);

}  // namespace canyon::bench
