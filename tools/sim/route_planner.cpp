#include "tools/sim/route_planner.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/counter_rng.hpp"

namespace canyon::sim {
namespace {

constexpr double kLateralAcceleration = 2.0;  // m/s^2 a driver accepts in a turn
constexpr double kStopLineSetback = 1.0;      // stop line this far before the crossing street's kerb

const Eigen::Vector2d kDirections[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

Eigen::Vector2d right_of(int direction) {
  const Eigen::Vector2d& d = kDirections[direction];
  return {d.y(), -d.x()};
}

enum class Maneuver { kStraight, kRight, kLeft };

struct Junction {
  int i, j;
};

bool next_junction(const StreetGrid& grid, Junction at, int direction, Junction& next) {
  const int di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
  next = {at.i + di[direction], at.j + dj[direction]};
  return next.i >= 0 && next.j >= 0 && next.i < grid.nx() && next.j < grid.ny();
}

// Turns are sized by where the lanes' lines meet (see RoadPath::add_turn).
double right_turn_corner(const StreetGrid& grid, double offset) {
  // Hug the kerb corner without cutting it.
  return std::clamp(2.5 * (grid.half_width - offset), 4.0, 12.0);
}
double left_turn_corner(const StreetGrid& grid, double offset) { return std::max(5.0, grid.half_width + offset - 1.0); }

// Where the straight stretch before a maneuver ends, along the travel direction, from the junction centre.
double stretch_end(const StreetGrid& grid, Maneuver m, double offset) {
  switch (m) {
    case Maneuver::kStraight:
      return grid.half_width;
    case Maneuver::kRight:
      return -offset - right_turn_corner(grid, offset);
    case Maneuver::kLeft:
      return offset - left_turn_corner(grid, offset);
  }
  return 0.0;
}

Maneuver choose_maneuver(bool straight, bool right, bool left, Random& rng) {
  const double w_straight = straight ? 0.5 : 0.0, w_right = right ? 0.25 : 0.0, w_left = left ? 0.25 : 0.0;
  const double pick = rng.uniform() * (w_straight + w_right + w_left);
  if (pick < w_straight) return Maneuver::kStraight;
  if (pick < w_straight + w_right) return Maneuver::kRight;
  return Maneuver::kLeft;
}

}  // namespace

Route plan_grid_route(const StreetGrid& grid, const RouteStart& start, double min_length, double lane_change_chance,
                      bool may_turn, uint64_t key) {
  Random rng(key);
  int direction = start.direction;
  int lane = start.lane;
  Junction target;
  next_junction(grid, {start.i, start.j}, direction, target);
  const Eigen::Vector2d origin = grid.junction(start.i, start.j) + start.along * kDirections[direction] +
                                 grid.lane_offset(lane) * right_of(direction);
  Route route;
  route.path = RoadPath(origin, direction * 0.5 * M_PI);
  const int lanes = grid.lanes_per_direction;

  while (route.path.length() < min_length) {
    Junction after;
    const bool straight = next_junction(grid, target, direction, after);
    const bool right = next_junction(grid, target, (direction + 3) % 4, after);
    const bool left = next_junction(grid, target, (direction + 1) % 4, after);
    if (!may_turn && !straight) {
      // The grid ends at this junction (a corridor has no other): the route runs up to its stop line.
      const double to_centre = (grid.junction(target.i, target.j) - route.path.end().position).dot(kDirections[direction]);
      route.path.add_line(std::max(0.0, to_centre - grid.half_width - kStopLineSetback));
      break;
    }
    const Maneuver maneuver = may_turn ? choose_maneuver(straight, right, left, rng) : Maneuver::kStraight;

    int exit_lane = lane;
    if (maneuver == Maneuver::kRight) exit_lane = lanes - 1;
    if (maneuver == Maneuver::kLeft) exit_lane = 0;
    if (maneuver == Maneuver::kStraight && lanes > 1 && rng.chance(lane_change_chance)) {
      exit_lane = (lane + rng.integer(1, lanes - 1)) % lanes;
    }

    const Eigen::Vector2d junction = grid.junction(target.i, target.j);
    const double s_begin = route.path.length();
    const double to_centre = (junction - route.path.end().position).dot(kDirections[direction]);
    double length = to_centre + stretch_end(grid, maneuver, grid.lane_offset(exit_lane));
    constexpr double kShortestLaneChange = 30.0;
    if (exit_lane != lane && length < kShortestLaneChange) {
      exit_lane = lane;
      length = to_centre + stretch_end(grid, maneuver, grid.lane_offset(lane));
    }
    route.zone_starts.push_back(s_begin);
    route.zone_factors.push_back(rng.uniform(0.75, 1.0));
    if (exit_lane != lane) {
      const double change = std::clamp(length - 10.0, 20.0, 40.0);
      const double before = 0.5 * (length - change);
      route.path.add_line(before);
      route.path.add_shift(change, grid.lane_offset(lane) - grid.lane_offset(exit_lane));
      route.path.add_line(length - before - change);
      lane = exit_lane;
    } else {
      route.path.add_line(length);
    }
    const double stop = s_begin + to_centre - grid.half_width - kStopLineSetback;
    if (stop > s_begin) route.stops.push_back({stop, target.i, target.j, direction % 2 == 0 ? Axis::kX : Axis::kY});

    const double offset = grid.lane_offset(lane);
    if (maneuver != Maneuver::kStraight) {
      const bool turn_right = maneuver == Maneuver::kRight;
      const double corner = turn_right ? right_turn_corner(grid, offset) : left_turn_corner(grid, offset);
      const double turn_begin = route.path.length();
      const double angle = turn_right ? -0.5 * M_PI : 0.5 * M_PI;
      route.path.add_turn(corner, angle);
      const double peak = peak_curvature_of_turn(route.path.length() - turn_begin, angle);
      route.limits.push_back({turn_begin, route.path.length(), std::sqrt(kLateralAcceleration / peak)});
      direction = turn_right ? (direction + 3) % 4 : (direction + 1) % 4;
    }
    if (!next_junction(grid, target, direction, target)) break;
  }
  return route;
}

Route plan_block_walk(const Block& block, double inset, int laps) {
  constexpr double kCorner = 1.0;
  const double width = (block.x1 - block.x0) - 2 * inset - 2 * kCorner;
  const double depth = (block.y1 - block.y0) - 2 * inset - 2 * kCorner;
  Route route;
  route.path = RoadPath({0.5 * (block.x0 + block.x1), block.y0 + inset}, 0.0);
  route.path.add_line(0.5 * width);
  for (int lap = 0; lap < laps; ++lap) {
    route.path.add_turn(kCorner, 0.5 * M_PI);
    route.path.add_line(depth);
    route.path.add_turn(kCorner, 0.5 * M_PI);
    route.path.add_line(width);
    route.path.add_turn(kCorner, 0.5 * M_PI);
    route.path.add_line(depth);
    route.path.add_turn(kCorner, 0.5 * M_PI);
    route.path.add_line(width);
  }
  route.zone_starts.push_back(0.0);
  route.zone_factors.push_back(1.0);
  return route;
}

}  // namespace canyon::sim
