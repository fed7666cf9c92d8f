#pragma once
// A drivable path in the ground plane: straight lines, circular arcs and lane-change shifts, joined end to
// start and parameterised by the distance s along them. Vehicles, pedestrians and the ego all move along
// one of these.
#include <Eigen/Core>
#include <vector>

namespace canyon::sim {

struct PathPose {
  Eigen::Vector2d position;
  double heading = 0.0;  // radians, counter-clockwise from +x
};

class RoadPath {
 public:
  RoadPath() = default;
  RoadPath(Eigen::Vector2d start, double heading);

  void add_line(double length);
  // Turns by `angle` (left positive) on a circle of `radius`.
  void add_arc(double radius, double angle);
  // Drives `length` along the current heading while moving sideways by `left_shift` on a cosine blend,
  // ending parallel to where it started: a lane change.
  void add_shift(double length, double left_shift);

  PathPose sample(double s) const;  // s is clamped to [0, length()]
  double length() const { return pieces_.empty() ? 0.0 : pieces_.back().s0 + pieces_.back().length; }
  PathPose end() const { return {end_, end_heading_}; }

 private:
  enum class Kind { kLine, kArc, kShift };
  struct Piece {
    Kind kind;
    Eigen::Vector2d start;
    double heading;
    double s0;
    double length;
    double curvature;   // arcs
    double left_shift;  // shifts
  };
  const Piece& piece_at(double s) const;
  void push(Piece piece);

  std::vector<Piece> pieces_;
  Eigen::Vector2d end_ = Eigen::Vector2d::Zero();
  double end_heading_ = 0.0;
};

}  // namespace canyon::sim
