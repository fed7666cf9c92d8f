// Ego and traffic motion: routes keep to the carriageway and turn at junctions, the ego stops at red
// lights and accelerates again, and vehicles following each other in a lane keep apart.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/sim/city_layout.hpp"
#include "tools/sim/route_planner.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

// How far p keeps off the blocks (the kerb lines and their corners); negative when on a block.
double clearance_from_blocks(const StreetGrid& grid, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const Block& b : grid.blocks()) {
    const double dx = std::max(b.x0 - p.x(), p.x() - b.x1), dy = std::max(b.y0 - p.y(), p.y() - b.y1);
    const double outside = std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    best = std::min(best, dx < 0 && dy < 0 ? std::max(dx, dy) : outside);
  }
  return best;
}

TEST(Traffic, RoutesKeepToTheCarriagewayAndTurn) {
  const PresetParameters preset = preset_parameters(Preset::kCanyon);
  const StreetGrid grid = make_street_grid(preset, 600.0, 3);
  for (uint64_t key = 0; key < 5; ++key) {
    const Route route =
        plan_grid_route(grid, {grid.nx() / 2, grid.ny() / 2, int(key % 4), 1, 15.0}, 2000.0, 0.5, true, key);
    ASSERT_GE(route.path.length(), 2000.0);
    EXPECT_GE(route.limits.size(), 2u) << "turns";
    EXPECT_GE(route.stops.size(), 5u) << "junctions";
    for (double s = 0; s < route.path.length(); s += 1.0) {
      const PathPose p = route.path.sample(s);
      EXPECT_GE(clearance_from_blocks(grid, p.position), 0.5) << "route " << key << " at s = " << s;
    }
  }
}

TEST(Traffic, EgoStopsAtRedLightsAndDrivesOn) {
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = 600;  // a minute of traffic; only the world is built here
  options.seed = 2;
  const Simulation sim(options);
  const MotionTable& ego = sim.traffic().motion(0);
  ASSERT_TRUE(sim.traffic().agent(0).ego);
  bool stopped = false, moving_after_stop = false;
  double top_speed = 0.0;
  for (double t = 0; t < 60.0; t += 0.1) {
    const double v = ego.v_at(t);
    top_speed = std::max(top_speed, v);
    if (v < 0.05) stopped = true;
    if (stopped && v > 5.0) moving_after_stop = true;
  }
  EXPECT_TRUE(stopped);
  EXPECT_TRUE(moving_after_stop);
  EXPECT_GT(top_speed, 6.0);
}

// A corridor's grid has one junction at each end; the ego's straight route runs to the far one's stop line
// (it used to end at once, before any street, and the ego stood still).
TEST(Traffic, TheCorridorEgoDrivesAlongTheCorridor) {
  SimulationOptions options;
  options.preset = Preset::kCorridor;
  options.frames = 100;
  options.seed = 2;
  const Simulation sim(options);
  const double travel = (sim.ego().pose(sim.stamp(99)).translation() - sim.ego().pose(sim.stamp(0)).translation()).norm();
  EXPECT_GT(travel, 80.0);
  EXPECT_GT(sim.traffic().agent(0).route.path.length(), 1000.0);
}

TEST(Traffic, VehiclesInOneLaneKeepApart) {
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = 300;
  options.seed = 8;
  const Simulation sim(options);
  const Traffic& traffic = sim.traffic();
  std::size_t pairs = 0, overlaps = 0;
  for (double t = 0; t < 30.0; t += 1.0) {
    std::vector<Eigen::Isometry3d> poses;
    for (std::size_t k = 0; k < traffic.size(); ++k) poses.push_back(traffic.pose(k, t));
    for (std::size_t a = 0; a < traffic.size(); ++a) {
      if (!traffic.agent(a).drives) continue;
      const Eigen::Vector3d fa = poses[a].linear().col(0);
      for (std::size_t b = 0; b < traffic.size(); ++b) {
        if (a == b || !traffic.agent(b).drives || traffic.agent(a).level != traffic.agent(b).level) continue;
        if (fa.dot(poses[b].linear().col(0)) < 0.99) continue;  // same heading: following, not crossing
        const Eigen::Vector3d rel = poses[b].translation() - poses[a].translation();
        const double along = rel.dot(fa), lateral = (rel - along * fa).head<2>().norm();
        if (along <= 0 || along > 30.0 || lateral > 0.5) continue;
        ++pairs;
        const double bumpers = along - 0.5 * (traffic.agent(a).body.length + traffic.agent(b).body.length);
        overlaps += bumpers < 0.0 ? 1 : 0;
      }
    }
  }
  std::printf("%zu following pairs sampled, %zu overlapping\n", pairs, overlaps);
  EXPECT_GT(pairs, 50u);
  // Drivers follow the vehicle ahead but neither yield when turning into a lane nor look before a lane
  // change, so a merge now and then overlaps for a moment.
  EXPECT_LT(double(overlaps), 0.01 * double(pairs));
}

}  // namespace
}  // namespace canyon::sim
