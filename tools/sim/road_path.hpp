#pragma once
// A drivable path in the ground plane: straight lines, turns and lane-change shifts, joined end to start
// and parameterised by the distance s along them. Vehicles, pedestrians and the ego all move along one of
// these. Steering is continuous: turns and shifts start and end with zero curvature, so a vehicle's yaw
// rate rises and falls smoothly, as a driver turns the wheel.
#include <Eigen/Core>
#include <cmath>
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
  // Turns by `angle` (left positive) between two straights whose lines meet `corner_distance` ahead of
  // the turn's start (and behind its end), as a circular arc of that radius would. The curvature rises
  // and falls as sin^2 along the turn.
  void add_turn(double corner_distance, double angle);
  // Drives `length` along the current heading while moving sideways by `left_shift`, ending parallel to
  // where it started: a lane change.
  void add_shift(double length, double left_shift);

  PathPose sample(double s) const;  // s is clamped to [0, length()]
  double length() const { return pieces_.empty() ? 0.0 : pieces_.back().s0 + pieces_.back().length; }
  PathPose end() const { return {end_, end_heading_}; }

 private:
  enum class Kind { kLine, kTurn, kShift };
  struct Piece {
    Kind kind;
    Eigen::Vector2d start;
    double heading;
    double s0;
    double length;
    double amount;                       // turn angle or sideways shift
    std::vector<Eigen::Vector2d> nodes;  // turns: positions at equal steps along the piece
  };
  const Piece& piece_at(double s) const;
  void push(Piece piece);

  std::vector<Piece> pieces_;
  Eigen::Vector2d end_ = Eigen::Vector2d::Zero();
  double end_heading_ = 0.0;
};

// The largest curvature of a turn of `angle` over `length` (at its middle).
inline double peak_curvature_of_turn(double length, double angle) { return 2.0 * std::abs(angle) / length; }

}  // namespace canyon::sim
