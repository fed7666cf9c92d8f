#pragma once
// The street grid of a generated city: straight streets along x and along y, crossing at junctions with
// traffic lights, and the rectangular blocks between them. Right-hand traffic.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tools/sim/preset.hpp"

namespace canyon::sim {

enum class Axis { kX, kY };  // the direction a street runs

struct Block {
  int i = 0, j = 0;                       // between x_lines[i], x_lines[i+1] and y_lines[j], y_lines[j+1]
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // kerb lines
};

struct StreetGrid {
  std::vector<double> x_lines;  // x of the streets that run along y
  std::vector<double> y_lines;  // y of the streets that run along x
  int lanes_per_direction = 1;
  double lane_width = 3.5;
  double median_half_width = 0.0;
  double parking_width = 0.0;
  double half_width = 0.0;  // centreline to kerb
  uint64_t light_key = 0;

  // Offset of driving lane `lane` (0 = next to the centre) to the right of the direction of travel.
  double lane_offset(int lane) const { return median_half_width + (lane + 0.5) * lane_width; }
  Eigen::Vector2d junction(int i, int j) const { return {x_lines[i], y_lines[j]}; }
  int nx() const { return int(x_lines.size()); }
  int ny() const { return int(y_lines.size()); }
  std::vector<Block> blocks() const;

  // Traffic lights: each junction alternates green between the two axes on a 36 s cycle (15 s green and
  // 3 s amber each), phase-shifted per junction. True when traffic along `axis` may enter at time t.
  bool green(int i, int j, Axis axis, double t) const;
};

// A grid reaching at least `extent` metres from the origin in every direction, from the preset's block
// sizes. A corridor preset gets one street along x (y = 0) from -extent to +extent and two back streets.
StreetGrid make_street_grid(const PresetParameters& preset, double extent, uint64_t key);

}  // namespace canyon::sim
