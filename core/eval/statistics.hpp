#pragma once
// Summary statistics of an error sample, computed as numpy (and therefore evo's PE.get_statistic)
// computes them: population std (ddof = 0), the median of the two middle values for even sizes, and
// percentiles with numpy's default linear interpolation.
#include <cstddef>
#include <vector>

namespace canyon::eval {

struct Statistics {
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double std = 0.0;  // population standard deviation
  double min = 0.0;
  double max = 0.0;
  double sse = 0.0;  // sum of squared errors
  std::size_t count = 0;
};

// Each throws InputError on an empty sample.
double sse(const std::vector<double>& values);
double rmse(const std::vector<double>& values);
double mean(const std::vector<double>& values);
double median(const std::vector<double>& values);
double population_std(const std::vector<double>& values);
double min(const std::vector<double>& values);
double max(const std::vector<double>& values);
Statistics compute_statistics(const std::vector<double>& values);

// The q-th percentile, q in [0, 100], interpolated linearly between the closest ranks (numpy's default).
double percentile(const std::vector<double>& values, double q);

// Tukey's boxplot fence: a value above Q3 + 1.5 IQR is an outlier.
struct TukeyOutliers {
  double q1 = 0.0;
  double q3 = 0.0;
  double threshold = 0.0;
  std::vector<std::size_t> indices;  // positions of the outliers in the sample, ascending
  std::size_t count() const { return indices.size(); }
};
TukeyOutliers tukey_outliers(const std::vector<double>& values);

}  // namespace canyon::eval
