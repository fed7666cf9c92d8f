#pragma once
// How well an estimate fits the scans where no ground truth exists. For each k, the points of scan k+1
// (range-filtered, 0.25 m leaf) are moved into scan k by the estimated motion T_k^-1 T_k+1; the score of
// the pair is the median distance from those points to the nearest point of scan k (range-filtered, every
// point kept, so the floor is the scan's own sampling). The sequence's score averages the pairs.
#include <cstddef>
#include <vector>

#include "core/io/sequence.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::bench {

inline constexpr float kConsistencyLeaf = 0.25f;

struct ConsistencyScore {
  std::vector<double> per_pair;  // m, pair (k, k+1) at entry k
  double mean = 0.0;             // m
};

// `estimate` holds the first frames of `sequence`. Throws InputError when it has fewer than two poses.
ConsistencyScore consistency_score(const Sequence& sequence, const Trajectory& estimate, float min_range,
                                   float max_range);

}  // namespace canyon::bench
