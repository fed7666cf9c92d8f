#pragma once
// What a trajectory metric returns: one error per compared pair, the pairs (reference and estimate
// indices; APE pairs a pose with itself), and the statistics of the errors.
#include <vector>

#include "core/eval/pose_pairs.hpp"
#include "core/eval/statistics.hpp"

namespace canyon::eval {

struct MetricResult {
  std::vector<double> errors;
  IndexPairs pairs;
  Statistics statistics;
};

}  // namespace canyon::eval
