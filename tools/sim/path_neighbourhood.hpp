#pragma once
// Points along a drive in the ground plane, bucketed so that "how close does this rectangle come to the
// drive?" is cheap. The city is only built where the sensor can see it, and nothing may stand on a given
// trajectory.
#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace canyon::sim {

class PathNeighbourhood {
 public:
  explicit PathNeighbourhood(std::vector<Eigen::Vector2d> points);

  // Distance from the nearest point to the rectangle [x0, x1] x [y0, y1]; `limit` (or more) when none is
  // nearer than `limit`.
  double distance_to_rect(double x0, double y0, double x1, double y1, double limit) const;
  double distance_to(const Eigen::Vector2d& p, double limit) const {
    return distance_to_rect(p.x(), p.y(), p.x(), p.y(), limit);
  }
  // The bounding box of the points grown by `margin`: x0, y0, x1, y1.
  Eigen::Vector4d bounds(double margin) const;

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::pair<int64_t, uint32_t>> cells_;  // sorted (cell key, point index)
};

}  // namespace canyon::sim
