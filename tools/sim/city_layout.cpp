#include "tools/sim/city_layout.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/counter_rng.hpp"

namespace canyon::sim {
namespace {

constexpr double kLightCycle = 36.0;
constexpr double kGreen = 15.0;

// Street centrelines symmetric about 0, one block (plus the street) apart, reaching `extent`.
std::vector<double> street_lines(const PresetParameters& preset, double street_width, double extent, Random& rng) {
  std::vector<double> positive{0.0};
  while (positive.back() < extent) {
    positive.push_back(positive.back() + street_width + rng.uniform(preset.block_length_min, preset.block_length_max));
  }
  std::vector<double> negative{0.0};
  while (negative.back() > -extent) {
    negative.push_back(negative.back() - street_width - rng.uniform(preset.block_length_min, preset.block_length_max));
  }
  std::vector<double> lines(negative.rbegin(), negative.rend() - 1);
  lines.insert(lines.end(), positive.begin(), positive.end());
  return lines;
}

}  // namespace

std::vector<Block> StreetGrid::blocks() const {
  std::vector<Block> out;
  for (int j = 0; j + 1 < ny(); ++j) {
    for (int i = 0; i + 1 < nx(); ++i) {
      out.push_back({i, j, x_lines[i] + half_width, y_lines[j] + half_width, x_lines[i + 1] - half_width,
                     y_lines[j + 1] - half_width});
    }
  }
  return out;
}

bool StreetGrid::green(int i, int j, Axis axis, double t) const {
  const double offset = kLightCycle * unit_uniform(hash_key({light_key, uint64_t(i), uint64_t(j)}));
  const double phase = std::fmod(std::fmod(t + offset, kLightCycle) + kLightCycle, kLightCycle);
  const double axis_start = axis == Axis::kX ? 0.0 : 0.5 * kLightCycle;
  const double into = std::fmod(phase - axis_start + kLightCycle, kLightCycle);
  return into < kGreen;
}

StreetGrid make_street_grid(const PresetParameters& preset, double extent, uint64_t key) {
  StreetGrid grid;
  grid.lanes_per_direction = preset.lanes_per_direction;
  grid.lane_width = preset.lane_width;
  grid.median_half_width = preset.median_half_width;
  grid.parking_width = preset.parking_lanes ? 2.2 : 0.0;
  grid.half_width = preset.median_half_width + preset.lanes_per_direction * preset.lane_width + grid.parking_width;
  grid.light_key = hash_key({key, 0x11647});
  Random rng(hash_key({key, 0x941d}));
  if (preset.corridor) {
    // Walls stand between the street and back streets far enough behind them to stay out of sight.
    const double back = grid.half_width + preset.sidewalk_width + 40.0;
    grid.x_lines = {-extent, extent};
    grid.y_lines = {-back, 0.0, back};
    return grid;
  }
  grid.x_lines = street_lines(preset, 2 * grid.half_width, extent, rng);
  grid.y_lines = street_lines(preset, 2 * grid.half_width, extent, rng);
  return grid;
}

}  // namespace canyon::sim
