#include "tools/sim/traffic_setup.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/counter_rng.hpp"
#include "tools/sim/materials.hpp"
#include "tools/sim/scene_builder.hpp"

namespace canyon::sim {
namespace {

constexpr double kStartGap = 4.0;  // bumper to bumper, between vehicles placed in one lane

const Eigen::Vector2d kDirections[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

BodyShape vehicle_body(const PresetParameters& p, Random& rng) {
  const double pick = rng.uniform();
  if (pick < p.bus_share) return bus_shape();
  if (pick < p.bus_share + p.truck_share) return truck_shape();
  return car_shape(float(rng.uniform(material::kPaintDarkest, material::kPaintBrightest)));
}

// Draws a count with mean `expected` (its integer part, plus one more with the fraction's chance).
int draw_count(double expected, Random& rng) { return int(std::floor(expected + rng.uniform())); }

// Vehicles in each lane of the street from junction (i, j) towards the next one along `direction`.
void fill_street(const TrafficRequest& r, int i, int j, int direction, double level, bool on_deck,
                 std::vector<Agent>& agents, Random& rng) {
  const StreetGrid& grid = *r.grid;
  const PresetParameters& p = *r.preset;
  const int di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
  const int ni = i + di[direction], nj = j + dj[direction];
  if (ni < 0 || nj < 0 || ni >= grid.nx() || nj >= grid.ny()) return;
  const Eigen::Vector2d a = grid.junction(i, j), b = grid.junction(ni, nj);
  const Eigen::Vector2d middle = 0.5 * (a + b);
  const double span = (b - a).norm();
  if (r.drive->distance_to(middle, kVisibleRadius + 0.5 * span) >= kVisibleRadius + 0.5 * span) return;
  const double first = grid.half_width + 5.0, last = span - grid.half_width - 25.0;
  if (last <= first) return;
  for (int lane = 0; lane < grid.lanes_per_direction; ++lane) {
    const int count = draw_count(p.vehicles_per_lane_km * (last - first) / 1000.0, rng);
    std::vector<double> along;
    for (int n = 0; n < count; ++n) along.push_back(rng.uniform(first, last));
    std::sort(along.begin(), along.end());
    double previous_front = -1e9;
    for (const double s : along) {
      const Eigen::Vector2d at = a + s * kDirections[direction];
      BodyShape body = vehicle_body(p, rng);
      if (s - 0.5 * body.length < previous_front + kStartGap || (at - r.keep_free).norm() < 20.0) continue;
      previous_front = s + 0.5 * body.length;
      Agent agent;
      agent.body = std::move(body);
      agent.cruise_speed = p.traffic_speed * rng.uniform(0.85, 1.1);
      agent.level = level;
      const double length = (r.duration + kTrafficWarmUp) * agent.cruise_speed * 1.1 + 100.0;
      agent.route = plan_grid_route(grid, {i, j, direction, lane, s}, length, 0.2, !on_deck, rng.next());
      if (on_deck) agent.route.stops.clear();  // no lights up there
      agents.push_back(std::move(agent));
    }
  }
}

void add_pedestrians(const TrafficRequest& r, std::vector<Agent>& agents, Random& rng) {
  const PresetParameters& p = *r.preset;
  if (p.pedestrians_per_sidewalk_km <= 0) return;
  for (const Block& block : r.grid->blocks()) {
    if (r.drive->distance_to_rect(block.x0, block.y0, block.x1, block.y1, kVisibleRadius) >= kVisibleRadius) continue;
    const double inset = 0.5 * p.sidewalk_width;
    const double perimeter = 2.0 * ((block.x1 - block.x0) + (block.y1 - block.y0)) - 8.0 * inset;
    const int count = draw_count(p.pedestrians_per_sidewalk_km * perimeter / 1000.0, rng);
    for (int n = 0; n < count; ++n) {
      Agent agent;
      agent.body = pedestrian_shape();
      agent.drives = false;
      agent.cruise_speed = rng.uniform(1.1, 1.6);
      agent.level = p.kerb_height;
      const int laps = int(std::ceil((r.duration + kTrafficWarmUp) * agent.cruise_speed / perimeter)) + 2;
      agent.route = plan_block_walk(block, inset, laps);
      agent.initial_s = rng.uniform(0.0, perimeter);
      agents.push_back(std::move(agent));
    }
  }
}

}  // namespace

std::vector<Agent> populate_traffic(const TrafficRequest& r) {
  const PresetParameters& p = *r.preset;
  const StreetGrid& grid = *r.grid;
  Random rng(r.key);
  std::vector<Agent> agents;
  if (p.vehicles_per_lane_km > 0) {
    for (int j = 0; j < grid.ny(); ++j) {
      for (int i = 0; i < grid.nx(); ++i) {
        for (int direction = 0; direction < 4; ++direction) fill_street(r, i, j, direction, 0.0, false, agents, rng);
      }
    }
    // Deck traffic runs straight along the decks.
    for (int j = 0; j < grid.ny(); ++j) {
      if (!carries_deck(grid, Axis::kX, j, p.viaduct_street_interval)) continue;
      for (int i = 0; i < grid.nx(); ++i) {
        for (const int direction : {0, 2}) fill_street(r, i, j, direction, p.viaduct_levels[0], true, agents, rng);
      }
    }
    for (int i = 0; i < grid.nx(); ++i) {
      if (!carries_deck(grid, Axis::kY, i, p.viaduct_street_interval)) continue;
      for (int j = 0; j < grid.ny(); ++j) {
        for (const int direction : {1, 3}) fill_street(r, i, j, direction, p.viaduct_levels[1], true, agents, rng);
      }
    }
  }
  add_pedestrians(r, agents, rng);
  return agents;
}

double ego_route_length(const PresetParameters& preset, double duration) {
  return (duration + kTrafficWarmUp) * preset.ego_speed * 1.1 + 200.0;
}

Agent ego_agent(const PresetParameters& preset, const StreetGrid& grid, double duration, uint64_t key) {
  int i = 0, j = 0;
  for (int k = 0; k < grid.nx(); ++k) {
    if (std::abs(grid.x_lines[k]) < std::abs(grid.x_lines[i])) i = k;
  }
  for (int k = 0; k < grid.ny(); ++k) {
    if (std::abs(grid.y_lines[k]) < std::abs(grid.y_lines[j])) j = k;
  }
  if (preset.corridor) i = 0;
  Agent ego;
  ego.ego = true;
  ego.body = car_shape(material::kPaintDarkest);
  ego.cruise_speed = preset.ego_speed;
  const RouteStart start{i, j, 0, grid.lanes_per_direction - 1, grid.half_width + 15.0};
  ego.route = plan_grid_route(grid, start, ego_route_length(preset, duration), preset.lane_change_chance,
                              !preset.corridor, key);
  return ego;
}

}  // namespace canyon::sim
