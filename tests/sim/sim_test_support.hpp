#pragma once
// Helpers for the simulator tests: a sensor moving at constant velocity, a closed room every beam hits,
// and an exact point-to-surface distance over a scene's triangles (independent of the ray caster).
#include <Eigen/Geometry>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "tools/sim/ego_trajectory.hpp"
#include "tools/sim/scene.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim::test {

// T(t) = exp(t * twist) * start, twist = (omega, v) in the world frame.
class ConstantVelocityEgo : public EgoTrajectory {
 public:
  ConstantVelocityEgo(const Eigen::Isometry3d& start, const Eigen::Vector3d& omega, const Eigen::Vector3d& velocity)
      : start_(start), omega_(omega), velocity_(velocity) {}
  Eigen::Isometry3d pose(double t) const override;

 private:
  Eigen::Isometry3d start_;
  Eigen::Vector3d omega_, velocity_;
};

// The drives of benchmarks/recovery/hard_motion.sh: every 5th sweep (2 Hz keyframes) of a shaken, hand-held
// sensor (20-50 deg between frames), simulated rigid (no motion distortion).
SimulationOptions handheld_two_hertz(Preset preset, std::size_t frames, uint64_t seed);

// The points of a simulated scan that lie on the static world (the `moving` flag clear).
PointCloud static_points(const PointCloud& cloud);

// A closed box [-half, half]^3 seen from inside: every beam of every sensor returns from it.
StaticScene room_scene(double half, PointLabel label = PointLabel::kBuilding);

// Distance from points to the nearest triangle of a scene's static meshes, through a uniform grid.
class SurfaceDistance {
 public:
  SurfaceDistance(const StaticScene& scene, double cell = 4.0);
  // The distance from p to the nearest triangle, or `limit` when none lies within `limit`.
  double operator()(const Eigen::Vector3d& p, double limit) const;

 private:
  struct Triangle {
    Eigen::Vector3d a, b, c;
  };
  int64_t key(int64_t x, int64_t y, int64_t z) const { return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791); }
  std::vector<Triangle> triangles_;
  std::vector<std::pair<int64_t, uint32_t>> cells_;  // sorted (cell key, triangle)
  double cell_;
};

}  // namespace canyon::sim::test
