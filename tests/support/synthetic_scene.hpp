#pragma once
// A small analytic street (ground, building walls, poles, parked boxes) and a simulated HDL-32E-like
// sweep of it, for tests that need exact ground truth without the full simulator.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/types/point_cloud.hpp"

namespace canyon::test {

struct Box {
  Eigen::Vector3d min, max;
};
struct Pole {
  Eigen::Vector2d center;
  double radius, height;
};

struct SyntheticScene {
  double ground_z = 0.0;
  std::vector<Box> boxes;  // buildings and parked cars
  std::vector<Pole> poles;
};

// A street along +x with buildings on both sides, cross streets, poles and parked cars; same seed, same scene.
SyntheticScene make_street_scene(uint32_t seed, double length = 200.0);
// A long corridor: two parallel featureless walls and a flat ground, degenerate along x.
SyntheticScene make_corridor_scene(double length = 400.0);

struct SweepParams {
  int rings = 32;
  double min_elevation_deg = -30.67, max_elevation_deg = 10.67;
  int columns = 1800;
  double max_range = 100.0;
  double range_noise = 0.0;  // metres, Gaussian
  uint32_t seed = 1;
};

// Points in the sensor frame of T_world_sensor (no motion during the sweep), with ring and time.
PointCloud scan_scene(const SyntheticScene& scene, const Eigen::Isometry3d& T_world_sensor,
                      const SweepParams& params = {});

}  // namespace canyon::test
