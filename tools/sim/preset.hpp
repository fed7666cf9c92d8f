#pragma once
// The four kinds of drive the simulator generates, and the numbers that make them differ: street grid,
// buildings, street furniture, ground, traffic and the ego's driving.
#include <string>

namespace canyon::sim {

enum class Preset {
  kOpen,      // low-rise with gaps, parks and little traffic (the paper's Data1)
  kCanyon,    // 30-150 m towers on narrow streets, heavy traffic (the paper's Data2)
  kCorridor,  // one long street between continuous flat walls: registration is degenerate along it
  kViaduct,   // elevated decks on two levels above the streets, traffic on every level
};

// "open", "canyon", "corridor" or "viaduct"; throws InputError naming the choices otherwise.
Preset preset_by_name(const std::string& name);
std::string preset_name(Preset preset);

struct PresetParameters {
  // Street grid (metres). Blocks are rectangles between street centrelines.
  double block_length_min = 60.0;
  double block_length_max = 100.0;
  int lanes_per_direction = 1;
  double lane_width = 3.5;
  double median_half_width = 0.0;  // half the gap between the two directions
  bool parking_lanes = false;      // a 2.2 m parking lane along each kerb
  double sidewalk_width = 4.0;
  double kerb_height = 0.15;

  // Buildings, along the block frontage.
  double building_height_min = 5.0;
  double building_height_max = 15.0;
  double lot_width_min = 12.0;
  double lot_width_max = 30.0;
  double building_depth_min = 10.0;
  double building_depth_max = 25.0;
  double frontage_gap_chance = 0.3;  // a lot left empty
  double tower_chance = 0.0;         // a tower of reduced footprint on a podium
  double park_chance = 0.0;          // a block with trees and no buildings

  // Street furniture spacing along each kerb (0: none).
  double tree_spacing = 0.0;
  double pole_spacing = 0.0;
  double parked_car_chance = 0.0;  // per parking slot

  // Ground: a plane of this grade (rise over run) plus a slow undulation.
  double grade = 0.0;
  double undulation_amplitude = 0.0;
  double undulation_wavelength = 400.0;

  // Traffic.
  double vehicles_per_lane_km = 0.0;
  double pedestrians_per_sidewalk_km = 0.0;
  double bus_share = 0.1;
  double truck_share = 0.1;
  double traffic_speed = 11.0;  // m/s
  double ego_speed = 11.0;
  double lane_change_chance = 0.0;  // per straight stretch of the ego's route

  // Viaducts: every n-th street of each direction carries a deck (0: none).
  int viaduct_street_interval = 0;
  double viaduct_levels[2] = {7.5, 14.0};  // deck top above the street: E-W decks, N-S decks

  bool corridor = false;  // one straight street, walls on both sides, no junctions
  double corridor_wall_height = 18.0;
};

PresetParameters preset_parameters(Preset preset);

}  // namespace canyon::sim
