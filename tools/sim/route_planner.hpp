#pragma once
// Routes through the street grid: a random walk from junction to junction that keeps to its lane, turns
// from the lane a driver would use (right from the kerb side, left from the centre), changes lanes on the
// straight stretches, and records where it must stop for a red light and how fast it may take each turn.
#include <cstdint>
#include <vector>

#include "tools/sim/city_layout.hpp"
#include "tools/sim/road_path.hpp"

namespace canyon::sim {

struct StopLine {
  double s = 0.0;  // along the route
  int i = 0, j = 0;
  Axis axis = Axis::kX;
};

struct SpeedLimit {
  double s_begin = 0.0, s_end = 0.0;
  double speed = 0.0;  // m/s
};

struct Route {
  RoadPath path;
  std::vector<StopLine> stops;       // in order of s
  std::vector<SpeedLimit> limits;    // turns, in order of s
  std::vector<double> zone_starts;   // s where each stretch starts ...
  std::vector<double> zone_factors;  // ... and its share of the cruise speed there
};

// Where a route starts: on the street between junction (i, j) and the next one along `heading`
// (0, pi/2, pi or -pi/2), `along` metres past junction (i, j), in driving lane `lane`.
struct RouteStart {
  int i = 0, j = 0;
  int direction = 0;  // 0: +x, 1: +y, 2: -x, 3: -y
  int lane = 0;
  double along = 0.0;
};

// A route of at least `min_length` metres. Turns are taken at random unless `may_turn` is false (the
// route then goes straight until the grid ends).
Route plan_grid_route(const StreetGrid& grid, const RouteStart& start, double min_length, double lane_change_chance,
                      bool may_turn, uint64_t key);

// A loop around a block on its sidewalk, `inset` metres inside the kerb, `laps` times counter-clockwise
// from the middle of the block's south side.
Route plan_block_walk(const Block& block, double inset, int laps);

}  // namespace canyon::sim
