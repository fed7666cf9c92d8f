#include "core/eval/pose_pairs.hpp"

#include <cmath>
#include <sstream>

#include "core/eval/rotation_angle.hpp"
#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

IndexPairs pairs_of_consecutive(const std::vector<std::size_t>& ids) {
  IndexPairs pairs;
  for (std::size_t k = 1; k < ids.size(); ++k) pairs.emplace_back(ids[k - 1], ids[k]);
  return pairs;
}

IndexPairs pairs_by_frames(std::size_t n, std::size_t delta, bool all_pairs) {
  if (all_pairs) {
    IndexPairs pairs;
    for (std::size_t i = 0; i + delta < n; ++i) pairs.emplace_back(i, i + delta);
    return pairs;
  }
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < n; i += delta) ids.push_back(i);
  return pairs_of_consecutive(ids);
}

double step_length(const Trajectory& t, std::size_t k) {
  return (t.poses[k].translation() - t.poses[k - 1].translation()).norm();
}

IndexPairs pairs_by_path_length(const Trajectory& t, double delta, double tol, bool all_pairs) {
  const std::size_t n = t.size();
  if (all_pairs) {
    std::vector<double> travelled(n, 0.0);
    for (std::size_t k = 1; k < n; ++k) travelled[k] = travelled[k - 1] + step_length(t, k);
    IndexPairs pairs;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      // The path length from i never decreases with j, so the j closest to delta sits where delta is
      // crossed. numpy's argmin keeps the first of equal candidates: the first pose of a standstill, and
      // the shorter side on a tie.
      const auto from_i = [&](std::size_t j) { return travelled[j] - travelled[i]; };
      const auto first_reaching = [&](double length) {
        std::size_t lo = i + 1, hi = n;
        while (lo < hi) {
          const std::size_t mid = lo + (hi - lo) / 2;
          if (from_i(mid) < length) lo = mid + 1; else hi = mid;
        }
        return lo;
      };
      const std::size_t above = first_reaching(delta);
      std::size_t best = above;
      if (above > i + 1) {
        const std::size_t below = first_reaching(from_i(above - 1));
        if (above == n || std::abs(from_i(below) - delta) <= std::abs(from_i(above) - delta)) best = below;
      }
      if (std::abs(from_i(best) - delta) <= tol) pairs.emplace_back(i, best);
    }
    return pairs;
  }
  std::vector<std::size_t> ids;
  double path = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) path += step_length(t, k);
    if (path >= delta) {
      ids.push_back(k);
      path = 0.0;
    }
  }
  return pairs_of_consecutive(ids);
}

double relative_angle(const Trajectory& t, std::size_t i, std::size_t j) {
  return rotation_angle_of(t.poses[i].linear().transpose() * t.poses[j].linear());
}

IndexPairs pairs_by_angle(const Trajectory& t, double delta, double tol, bool all_pairs) {
  const std::size_t n = t.size();
  IndexPairs pairs;
  if (all_pairs) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const double angle = relative_angle(t, i, j);
        if (angle >= delta - tol && angle <= delta + tol) pairs.emplace_back(i, j);
      }
    }
    return pairs;
  }
  double accumulated = 0.0;
  std::size_t start = 0;
  for (std::size_t k = 1; k < n; ++k) {
    accumulated += relative_angle(t, k - 1, k);
    if (accumulated >= delta) {
      pairs.emplace_back(start, k);
      accumulated = 0.0;
      start = k;
    }
  }
  return pairs;
}

std::string describe(const PairOptions& o) {
  std::ostringstream s;
  s << "delta " << o.delta << " " << to_string(o.unit) << (o.all_pairs ? " (all pairs)" : " (consecutive pairs)");
  return s.str();
}

}  // namespace

IndexPairs select_pose_pairs(const Trajectory& trajectory, const PairOptions& options) {
  const double delta = options.delta;
  if (!(delta > 0.0) || !std::isfinite(delta)) throw InputError(describe(options) + ": delta must be a positive number");
  IndexPairs pairs;
  switch (options.unit) {
    case DeltaUnit::kFrames:
      if (delta != std::floor(delta)) throw InputError(describe(options) + ": a delta in frames must be whole");
      // Checked before the cast: a double beyond size_t's range (1e20) converts to anything, 0 included,
      // and a step of 0 never ends the walk.
      if (delta > double(trajectory.size())) {
        throw InputError(describe(options) + " is longer than the trajectory (" + std::to_string(trajectory.size()) +
                         " poses); use a smaller delta");
      }
      pairs = pairs_by_frames(trajectory.size(), std::size_t(delta), options.all_pairs);
      break;
    case DeltaUnit::kMeters:
      pairs = pairs_by_path_length(trajectory, delta, delta * options.rel_delta_tol, options.all_pairs);
      break;
    case DeltaUnit::kDegrees:
    case DeltaUnit::kRadians: {
      // Angle-axis angles lie in [0, pi]. Sums and delta are compared in radians (some evo versions
      // compare a sum in degrees with a delta converted to radians).
      const double to_radians = options.unit == DeltaUnit::kDegrees ? M_PI / 180.0 : 1.0;
      if (delta * to_radians > M_PI) throw InputError(describe(options) + ": an angular delta cannot exceed 180 degrees");
      pairs = pairs_by_angle(trajectory, delta * to_radians, delta * options.rel_delta_tol * to_radians,
                             options.all_pairs);
      break;
    }
  }
  if (pairs.empty()) {
    throw InputError(describe(options) + " selects no pose pair among " + std::to_string(trajectory.size()) +
                     " poses; use a smaller delta" + (options.all_pairs ? " or a larger tolerance" : ""));
  }
  return pairs;
}

std::string to_string(DeltaUnit unit) {
  switch (unit) {
    case DeltaUnit::kFrames: return "frames";
    case DeltaUnit::kMeters: return "meters";
    case DeltaUnit::kDegrees: return "degrees";
    case DeltaUnit::kRadians: return "radians";
  }
  return "unknown";
}

std::string symbol_of(DeltaUnit unit) {
  switch (unit) {
    case DeltaUnit::kFrames: return "frames";
    case DeltaUnit::kMeters: return "m";
    case DeltaUnit::kDegrees: return "deg";
    case DeltaUnit::kRadians: return "rad";
  }
  return "";
}

}  // namespace canyon::eval
