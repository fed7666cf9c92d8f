#include "core/eval/association.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

// For each query stamp, numpy's argmin of |candidates - query|: the nearest candidate, the lowest index
// among equally near ones. Candidates are searched in sorted order instead of one by one.
class NearestStamp {
 public:
  explicit NearestStamp(std::vector<double> candidates) : values_(std::move(candidates)), order_(values_.size()) {
    std::iota(order_.begin(), order_.end(), std::size_t(0));
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return values_[a] < values_[b]; });
  }

  // The index of the nearest candidate and its distance.
  std::pair<std::size_t, double> find(double query) const {
    const std::size_t above = first_not_below(query);
    std::size_t best = order_.size();
    double best_diff = 0.0;
    const auto consider = [&](std::size_t rank) {
      const std::size_t index = order_[rank];
      const double diff = std::abs(values_[index] - query);
      if (best == order_.size() || diff < best_diff || (diff == best_diff && index < best)) {
        best = index;
        best_diff = diff;
      }
    };
    if (above < order_.size()) consider(above);
    // The first of the candidates just below the query (stable sorting keeps equal stamps by index).
    if (above > 0) consider(first_not_below(values_[order_[above - 1]]));
    return {best, best_diff};
  }

 private:
  std::size_t first_not_below(double value) const {
    return std::size_t(std::partition_point(order_.begin(), order_.end(),
                                            [&](std::size_t i) { return values_[i] < value; }) -
                       order_.begin());
  }

  std::vector<double> values_;
  std::vector<std::size_t> order_;
};

}  // namespace

Association associate(const std::vector<double>& reference_stamps, const std::vector<double>& estimate_stamps,
                      const AssociationOptions& options) {
  // evo shifts the longer trajectory's stamps: by +offset when that is the estimate, else by -offset.
  const bool estimate_longer = estimate_stamps.size() > reference_stamps.size();
  const std::vector<double>& shorter = estimate_longer ? reference_stamps : estimate_stamps;
  std::vector<double> longer = estimate_longer ? estimate_stamps : reference_stamps;
  const double shift = estimate_longer ? options.offset : -options.offset;
  for (double& stamp : longer) stamp += shift;

  Association a;
  if (!longer.empty()) {
    const NearestStamp nearest(longer);
    for (std::size_t i = 0; i < shorter.size(); ++i) {
      const auto [match, diff] = nearest.find(shorter[i]);
      if (!(diff <= options.max_diff)) continue;
      a.reference_indices.push_back(estimate_longer ? i : match);
      a.estimate_indices.push_back(estimate_longer ? match : i);
    }
  }
  if (a.size() == 0) {
    std::ostringstream s;
    s << "no timestamps match between the reference (" << reference_stamps.size() << " stamps) and the estimate ("
      << estimate_stamps.size() << " stamps) with max. time difference " << options.max_diff << " s and offset "
      << options.offset << " s";
    throw InputError(s.str());
  }
  return a;
}

Trajectory select_poses(const Trajectory& trajectory, const std::vector<std::size_t>& indices) {
  Trajectory out;
  out.stamps.reserve(indices.size());
  out.poses.reserve(indices.size());
  for (std::size_t i : indices) out.push_back(trajectory.stamps.at(i), trajectory.poses.at(i));
  return out;
}

}  // namespace canyon::eval
