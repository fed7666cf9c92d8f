#include "tools/sim/path_neighbourhood.hpp"

#include <algorithm>
#include <cmath>

namespace canyon::sim {
namespace {

constexpr double kCell = 50.0;

int64_t cell_of(double v) { return int64_t(std::floor(v / kCell)); }
int64_t key_of(int64_t cx, int64_t cy) { return cx * 2000003 + cy; }

}  // namespace

PathNeighbourhood::PathNeighbourhood(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  cells_.reserve(points_.size());
  for (uint32_t k = 0; k < points_.size(); ++k) {
    cells_.push_back({key_of(cell_of(points_[k].x()), cell_of(points_[k].y())), k});
  }
  std::sort(cells_.begin(), cells_.end());
}

double PathNeighbourhood::distance_to_rect(double x0, double y0, double x1, double y1, double limit) const {
  double best = limit;
  for (int64_t cx = cell_of(x0 - limit); cx <= cell_of(x1 + limit); ++cx) {
    for (int64_t cy = cell_of(y0 - limit); cy <= cell_of(y1 + limit); ++cy) {
      const int64_t key = key_of(cx, cy);
      for (auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(key, uint32_t(0)));
           it != cells_.end() && it->first == key; ++it) {
        const Eigen::Vector2d& p = points_[it->second];
        const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
        const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
        best = std::min(best, std::sqrt(dx * dx + dy * dy));
      }
    }
  }
  return best;
}

Eigen::Vector4d PathNeighbourhood::bounds(double margin) const {
  Eigen::Vector2d lo = points_.front(), hi = points_.front();
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo.x() - margin, lo.y() - margin, hi.x() + margin, hi.y() + margin};
}

}  // namespace canyon::sim
