// The ground truth is exact: every static point, put into the world by the ground-truth pose, lies on a
// surface of the scene within the range noise (3 sigma). Distances are measured to the scene's
// triangles directly, not by casting again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/sim/sim_test_support.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

// Float coordinates a kilometre from the origin round to about 0.1 mm.
constexpr double kRounding = 5e-4;

struct Distances {
  double worst = 0.0;
  std::size_t static_points = 0, beyond = 0;
};

template <typename PoseOf>
Distances distances_to_scene(const test::SurfaceDistance& surface, const Frame& frame, double tolerance,
                             PoseOf pose_of) {
  Distances d;
  const PointCloud& c = frame.cloud;
  for (std::size_t n = 0; n < c.size(); ++n) {
    if (c.moving[n]) continue;
    const Eigen::Vector3d p(c.points[n].x, c.points[n].y, c.points[n].z);
    const double distance = surface(pose_of(c.time[n]) * p, 1.0);
    d.worst = std::max(d.worst, distance);
    d.beyond += distance > tolerance ? 1 : 0;
    ++d.static_points;
  }
  return d;
}

void expect_static_points_on_surfaces(Preset preset, const std::string& sensor) {
  SimulationOptions options;
  options.preset = preset;
  options.sensor = sensor;
  options.frames = 2;
  options.seed = 21;
  options.distortion = false;
  Simulation sim(options);
  const test::SurfaceDistance surface(sim.scene(), 6.0);
  const double tolerance = 3.0 * sim.sensor().range_noise_sigma_m + kRounding;
  for (std::size_t k = 0; k < sim.frames(); ++k) {
    const Frame frame = sim.simulate_frame(k);
    const Distances d = distances_to_scene(surface, frame, tolerance, [&](float) { return frame.record.pose; });
    std::printf("%s %s frame %zu: %zu static points, farthest %.4f m from a surface (limit %.4f)\n",
                preset_name(preset).c_str(), sensor.c_str(), k, d.static_points, d.worst, tolerance);
    EXPECT_GT(d.static_points, 10000u);
    EXPECT_EQ(d.beyond, 0u);
  }
}

TEST(GroundTruth, StaticPointsLieOnTheCanyonWithoutDistortion) {
  expect_static_points_on_surfaces(Preset::kCanyon, "hdl32e");
}
TEST(GroundTruth, StaticPointsLieOnTheViaductsWithoutDistortion) {
  expect_static_points_on_surfaces(Preset::kViaduct, "hdl64e");
}
TEST(GroundTruth, StaticPointsLieOnTheOpenCityWithoutDistortion) {
  expect_static_points_on_surfaces(Preset::kOpen, "vlp16");
}

TEST(GroundTruth, DistortedPointsLieOnSurfacesAtTheirOwnFiringTimes) {
  SimulationOptions options;
  options.preset = Preset::kOpen;
  options.frames = 1;
  options.seed = 4;
  Simulation sim(options);
  const test::SurfaceDistance surface(sim.scene(), 6.0);
  const double tolerance = 3.0 * sim.sensor().range_noise_sigma_m + kRounding;
  const Frame frame = sim.simulate_frame(0);
  const double stamp = frame.record.stamp;
  const Distances own =
      distances_to_scene(surface, frame, tolerance, [&](float t) { return sim.ego().pose(stamp + t); });
  const Distances frozen = distances_to_scene(surface, frame, tolerance, [&](float) { return frame.record.pose; });
  const double speed = (sim.ego().pose(stamp + 0.1).translation() - frame.record.pose.translation()).norm() / 0.1;
  std::printf(
      "ego at %.1f m/s: with the pose at each firing time the farthest static point is %.4f m off, with the "
      "stamp's pose %zu of %zu points are beyond %.3f m\n",
      speed, own.worst, frozen.beyond, frozen.static_points, tolerance);
  EXPECT_GT(speed, 3.0);
  EXPECT_EQ(own.beyond, 0u);
  // Ground points slide along the ground, but walls and poles show the motion.
  EXPECT_GT(frozen.beyond, frozen.static_points / 20) << "a moving sensor distorts the scan";
  EXPECT_GT(frozen.worst, 0.5 * speed * 0.1) << "up to the distance driven in one sweep";
}

}  // namespace
}  // namespace canyon::sim
