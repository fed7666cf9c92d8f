#include "core/eval/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

void require_values(const std::vector<double>& values, const char* what) {
  if (values.empty()) throw InputError(std::string(what) + " of an empty sample is undefined");
}

std::vector<double> sorted(const std::vector<double>& values) {
  std::vector<double> s = values;
  std::sort(s.begin(), s.end());
  return s;
}

// numpy's _lerp: interpolates from whichever end is nearer, so t = 1 returns b exactly.
double lerp(double a, double b, double t) {
  const double diff = b - a;
  return t >= 0.5 ? b - diff * (1.0 - t) : a + diff * t;
}

}  // namespace

double sse(const std::vector<double>& values) {
  require_values(values, "sse");
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return sum;
}

double rmse(const std::vector<double>& values) {
  require_values(values, "rmse");
  return std::sqrt(sse(values) / double(values.size()));
}

double mean(const std::vector<double>& values) {
  require_values(values, "mean");
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / double(values.size());
}

double median(const std::vector<double>& values) {
  require_values(values, "median");
  const std::vector<double> s = sorted(values);
  const std::size_t n = s.size();
  return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2.0;
}

double population_std(const std::vector<double>& values) {
  const double m = mean(values);
  double sum = 0.0;
  for (double v : values) sum += (v - m) * (v - m);
  return std::sqrt(sum / double(values.size()));
}

double min(const std::vector<double>& values) {
  require_values(values, "min");
  return *std::min_element(values.begin(), values.end());
}

double max(const std::vector<double>& values) {
  require_values(values, "max");
  return *std::max_element(values.begin(), values.end());
}

Statistics compute_statistics(const std::vector<double>& values) {
  require_values(values, "statistics");
  Statistics s;
  s.rmse = rmse(values);
  s.mean = mean(values);
  s.median = median(values);
  s.std = population_std(values);
  s.min = min(values);
  s.max = max(values);
  s.sse = sse(values);
  s.count = values.size();
  return s;
}

double percentile(const std::vector<double>& values, double q) {
  require_values(values, "a percentile");
  if (!(q >= 0.0 && q <= 100.0)) throw InputError("percentile " + std::to_string(q) + " is outside [0, 100]");
  const std::vector<double> s = sorted(values);
  const double rank = q / 100.0 * double(s.size() - 1);
  const std::size_t below = std::size_t(std::floor(rank));
  const std::size_t above = std::min(below + 1, s.size() - 1);
  return lerp(s[below], s[above], rank - double(below));
}

TukeyOutliers tukey_outliers(const std::vector<double>& values) {
  TukeyOutliers t;
  t.q1 = percentile(values, 25.0);
  t.q3 = percentile(values, 75.0);
  t.threshold = t.q3 + 1.5 * (t.q3 - t.q1);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] > t.threshold) t.indices.push_back(i);
  }
  return t;
}

}  // namespace canyon::eval
