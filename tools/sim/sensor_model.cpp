#include "tools/sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/types/error.hpp"

namespace canyon::sim {
namespace {

constexpr double kMicro = 1e-6;

// Rings are elevation ranks, 0 = lowest, as the ROS driver numbers them.
void assign_rings(SensorModel& sensor) {
  std::vector<std::size_t> order(sensor.lasers.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sensor.lasers[a].elevation_deg < sensor.lasers[b].elevation_deg;
  });
  for (std::size_t rank = 0; rank < order.size(); ++rank) sensor.lasers[order[rank]].ring = uint16_t(rank);
}

}  // namespace

int SensorModel::sequences_per_sweep() const { return int(std::floor(sweep_period_s() / sequence_period_s + 1e-9)); }

double SensorModel::detection_range(double apparent_reflectivity) const {
  const double ratio = std::max(apparent_reflectivity, 0.0) / reflectivity_at_max_range;
  return max_range_m * std::min(1.0, std::sqrt(ratio));
}

Eigen::Vector3d beam_direction(double elevation_rad, double azimuth_rad) {
  const double c = std::cos(elevation_rad);
  return {c * std::cos(azimuth_rad), -c * std::sin(azimuth_rad), std::sin(elevation_rad)};
}

SensorModel hdl32e() {
  SensorModel s;
  s.name = "hdl32e";
  // HDL-32E manual: firing order laser 0..31 alternates the lower and upper halves of the fan,
  // -30.67, -9.33, -29.33, -8.00, ... in 4/3-degree steps (the manual's two-decimal table).
  const double elevations[32] = {-30.67, -9.33,  -29.33, -8.00,  -28.00, -6.67,  -26.67, -5.33,  -25.33, -4.00,  -24.00,
                                 -2.67,  -22.67, -1.33,  -21.33, 0.00,   -20.00, 1.33,   -18.67, 2.67,   -17.33, 4.00,
                                 -16.00, 5.33,   -14.67, 6.67,   -13.33, 8.00,   -12.00, 9.33,   -10.67, 10.67};
  for (int i = 0; i < 32; ++i) {
    // One full firing cycle every 46.08 us; lasers fire in pairs 1.152 us apart (the Velodyne driver's
    // HDL-32E timing table).
    s.lasers.push_back({elevations[i], 1.152 * kMicro * double(i / 2), 0});
  }
  s.sequence_period_s = 46.08 * kMicro;
  s.min_range_m = 0.4;  // the driver calibration's minimum (velodyne_reference summary.json)
  s.max_range_m = 100.0;
  s.reflectivity_at_max_range = 0.4;  // the data sheet's 80-100 m names no reflectivity: 100 m at 40 %
  s.range_noise_sigma_m = 0.02;       // data sheet: < 2 cm accuracy
  assign_rings(s);
  return s;
}

SensorModel vlp16() {
  SensorModel s;
  s.name = "vlp16";
  // VLP-16 manual: laser 0..15 fire in order at -15, 1, -13, 3, ... 15 degrees, one every 2.304 us;
  // 16 firings and a recharge make a 55.296 us sequence (two sequences per data block).
  for (int i = 0; i < 16; ++i) {
    const double elevation = (i % 2 == 0) ? -15.0 + i : 1.0 + (i - 1);
    s.lasers.push_back({elevation, 2.304 * kMicro * i, 0});
  }
  s.sequence_period_s = 55.296 * kMicro;
  s.min_range_m = 0.4;
  s.max_range_m = 100.0;              // data sheet: up to 100 m
  s.reflectivity_at_max_range = 0.4;  // as the HDL-32E
  s.range_noise_sigma_m = 0.03;       // data sheet: +-3 cm typical
  assign_rings(s);
  return s;
}

SensorModel hdl64e() {
  SensorModel s;
  s.name = "hdl64e";
  // HDL-64E S2 data sheet: +2 to -24.8 degrees in 64 equally spaced steps (KITTI's sensor). The upper
  // block (the 32 highest) and the lower block fire together, laser k of one with laser k of the other;
  // 1.33 M points/s means one 64-laser firing every 48 us, so pairs fire 1.5 us apart.
  const double step = 26.8 / 63.0;
  for (int k = 0; k < 32; ++k) {
    s.lasers.push_back({2.0 - k * step, 1.5 * kMicro * k, 0});
    s.lasers.push_back({2.0 - (k + 32) * step, 1.5 * kMicro * k, 0});
  }
  s.sequence_period_s = 48.0 * kMicro;
  s.min_range_m = 0.9;  // the ROS driver's default minimum range
  s.max_range_m = 120.0;
  s.reflectivity_at_max_range = 0.8;  // data sheet: 120 m for cars and foliage (~80%), 50 m for pavement
  s.range_noise_sigma_m = 0.02;       // data sheet: < 2 cm (1 sigma)
  assign_rings(s);
  return s;
}

SensorModel sensor_by_name(const std::string& name) {
  if (name == "hdl32e") return hdl32e();
  if (name == "vlp16") return vlp16();
  if (name == "hdl64e") return hdl64e();
  throw InputError("unknown sensor '" + name + "' (choose hdl32e, vlp16 or hdl64e)");
}

}  // namespace canyon::sim
