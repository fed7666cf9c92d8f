#pragma once
// Who is on the streets when the drive starts: vehicles in every lane the sensor will see (on the decks
// too), at the preset's density, and pedestrians walking round the blocks.
#include <cstdint>
#include <vector>

#include "tools/sim/city_layout.hpp"
#include "tools/sim/path_neighbourhood.hpp"
#include "tools/sim/preset.hpp"
#include "tools/sim/traffic.hpp"

namespace canyon::sim {

constexpr double kTrafficWarmUp = 10.0;  // seconds the traffic runs before the first frame

struct TrafficRequest {
  const PresetParameters* preset = nullptr;
  const StreetGrid* grid = nullptr;
  const PathNeighbourhood* drive = nullptr;
  double duration = 0.0;                   // seconds every route must last after the warm-up
  Eigen::Vector2d keep_free = {1e9, 1e9};  // no vehicle starts within 20 m of here (the ego)
  uint64_t key = 0;
};

std::vector<Agent> populate_traffic(const TrafficRequest& request);

// How far the ego's route must reach for a drive of `duration` seconds (after the warm-up).
double ego_route_length(const PresetParameters& preset, double duration);

// The ego's route: from the street through the origin, heading +x in the kerb-side lane (a corridor:
// straight along its one street from the west end).
Agent ego_agent(const PresetParameters& preset, const StreetGrid& grid, double duration, uint64_t key);

}  // namespace canyon::sim
