#pragma once
// Builds the static city around a drive: ground with its grades, sidewalk slabs with kerbs, buildings,
// street furniture (trees, street lights, traffic-light poles, parked cars) and viaduct decks, all from
// the preset and the seed, only where the sensor can see them.
#include <cstdint>
#include <vector>

#include "tools/sim/city_layout.hpp"
#include "tools/sim/path_neighbourhood.hpp"
#include "tools/sim/preset.hpp"
#include "tools/sim/scene.hpp"

namespace canyon::sim {

// Everything farther than this from the drive is left unbuilt: beyond the sensors' 120 m reach, plus the
// 100 m the skyline factor looks.
constexpr double kVisibleRadius = 150.0;

struct CityRequest {
  const PresetParameters* preset = nullptr;
  const StreetGrid* grid = nullptr;
  HeightField ground;
  const PathNeighbourhood* drive = nullptr;       // where the sensor goes
  const PathNeighbourhood* keep_clear = nullptr;  // nothing stands within `clearance` of these (or null)
  double clearance = 6.0;
  uint64_t key = 0;
};

StaticScene build_city(const CityRequest& request);

// The ground of a preset: its grade in a seeded direction plus a slow undulation of the same phase.
HeightField preset_ground(const PresetParameters& preset, const Eigen::Vector4d& bounds, uint64_t key);
// Ground under a given trajectory: `below` metres under its positions, filled in smoothly elsewhere.
HeightField ground_under(const std::vector<Eigen::Vector3d>& positions, double below, const Eigen::Vector4d& bounds);

// Whether street `index` of those running along `axis` carries a viaduct deck: every `interval`-th,
// counted from the street through the origin (where drives start).
bool carries_deck(const StreetGrid& grid, Axis axis, int index, int interval);

// Parts of the city in their own files.
void add_street_furniture(StaticScene& scene, const CityRequest& request, const Block& block, uint64_t key);
void add_viaducts(StaticScene& scene, const CityRequest& request);

}  // namespace canyon::sim
