#pragma once
// Which pose pairs a relative metric compares (evo's filters.filter_pairs_by_*), built from one trajectory.
//   frames   consecutive: indices 0, d, 2d, ... paired in turn; all_pairs: (i, i + d) for every i.
//   meters   consecutive: walk the path summing step lengths and record an index whenever the sum reaches
//            d, then restart the sum; index 0 is not recorded. Pairs are consecutive recorded indices.
//            all_pairs: for each i the j > i whose path length from i is closest to d (first on ties),
//            kept if it is within d * rel_delta_tol of d.
//   degrees, radians: the same with angles. consecutive: the relative rotation angle of each step is
//            summed; a pair (start, k) closes when the sum reaches d. all_pairs: every j > i whose direct
//            relative angle to i lies within d +- d * rel_delta_tol.
#include <cstddef>
#include <utility>
#include <vector>

#include "core/types/trajectory.hpp"

namespace canyon::eval {

using IndexPair = std::pair<std::size_t, std::size_t>;
using IndexPairs = std::vector<IndexPair>;

enum class DeltaUnit { kFrames, kMeters, kDegrees, kRadians };

struct PairOptions {
  double delta = 1.0;
  DeltaUnit unit = DeltaUnit::kFrames;
  bool all_pairs = false;
  double rel_delta_tol = 0.1;  // evo's default; only all_pairs with a metric or angular delta uses it
};

// Throws InputError for a delta that is not positive and finite (or, in frames, not whole or more than the
// trajectory's poses; in angles, beyond 180 degrees) and when no pair qualifies.
IndexPairs select_pose_pairs(const Trajectory& trajectory, const PairOptions& options);

// "frames", "meters", "degrees", "radians"; evo's unit symbols "frames", "m", "deg", "rad" for reports.
std::string to_string(DeltaUnit unit);
std::string symbol_of(DeltaUnit unit);

}  // namespace canyon::eval
