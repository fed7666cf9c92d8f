#include "tools/sim/preset.hpp"

#include "core/types/error.hpp"

namespace canyon::sim {

Preset preset_by_name(const std::string& name) {
  if (name == "open") return Preset::kOpen;
  if (name == "canyon") return Preset::kCanyon;
  if (name == "corridor") return Preset::kCorridor;
  if (name == "viaduct") return Preset::kViaduct;
  throw InputError("unknown preset '" + name + "' (choose open, canyon, corridor or viaduct)");
}

std::string preset_name(Preset preset) {
  switch (preset) {
    case Preset::kOpen:
      return "open";
    case Preset::kCanyon:
      return "canyon";
    case Preset::kCorridor:
      return "corridor";
    case Preset::kViaduct:
      return "viaduct";
  }
  return "open";
}

PresetParameters preset_parameters(Preset preset) {
  PresetParameters p;
  switch (preset) {
    case Preset::kOpen:
      p.block_length_min = 70.0;
      p.block_length_max = 120.0;
      p.lanes_per_direction = 2;
      p.parking_lanes = true;
      p.sidewalk_width = 5.0;
      p.building_height_min = 4.0;
      p.building_height_max = 15.0;
      p.building_depth_max = 20.0;
      p.frontage_gap_chance = 0.45;
      p.park_chance = 0.2;
      p.tree_spacing = 12.0;
      p.pole_spacing = 30.0;
      p.parked_car_chance = 0.3;
      p.grade = 0.02;
      p.undulation_amplitude = 3.0;
      p.undulation_wavelength = 500.0;
      p.vehicles_per_lane_km = 4.0;
      p.pedestrians_per_sidewalk_km = 8.0;
      p.traffic_speed = 12.0;
      p.ego_speed = 12.0;
      p.lane_change_chance = 0.3;
      break;
    case Preset::kCanyon:
      p.block_length_min = 50.0;
      p.block_length_max = 80.0;
      p.lanes_per_direction = 2;
      p.lane_width = 3.2;
      p.sidewalk_width = 3.5;
      p.building_height_min = 30.0;
      p.building_height_max = 150.0;
      p.lot_width_min = 15.0;
      p.lot_width_max = 35.0;
      p.building_depth_min = 15.0;
      p.building_depth_max = 30.0;
      p.frontage_gap_chance = 0.03;
      p.tower_chance = 0.5;
      p.pole_spacing = 25.0;
      p.tree_spacing = 30.0;
      p.grade = 0.015;
      p.undulation_amplitude = 1.5;
      p.vehicles_per_lane_km = 30.0;
      p.pedestrians_per_sidewalk_km = 60.0;
      p.traffic_speed = 9.0;
      p.ego_speed = 9.0;
      p.lane_change_chance = 0.4;
      break;
    case Preset::kCorridor:
      p.lanes_per_direction = 2;
      p.sidewalk_width = 3.0;
      p.corridor = true;
      p.ego_speed = 12.0;
      break;
    case Preset::kViaduct:
      p.block_length_min = 60.0;
      p.block_length_max = 100.0;
      p.lanes_per_direction = 2;
      p.median_half_width = 1.5;
      p.building_height_min = 10.0;
      p.building_height_max = 40.0;
      p.frontage_gap_chance = 0.2;
      p.tower_chance = 0.1;
      p.tree_spacing = 20.0;
      p.pole_spacing = 30.0;
      p.grade = 0.01;
      p.undulation_amplitude = 1.0;
      p.vehicles_per_lane_km = 12.0;
      p.pedestrians_per_sidewalk_km = 20.0;
      p.lane_change_chance = 0.3;
      p.viaduct_street_interval = 2;
      break;
  }
  return p;
}

}  // namespace canyon::sim
