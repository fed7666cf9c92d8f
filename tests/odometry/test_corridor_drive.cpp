// A drive from a street with poles, cars and buildings into a featureless corridor (two flat walls and the
// ground): inside, nothing fixes the travel along the corridor. With solution remapping on (the default), the
// Gauss-Newton update leaves that direction to the constant-velocity prediction learned on the street, and the
// odometry keeps driving; with it off, the sweeps' ring pattern on the ground pulls every registration to zero
// travel and the trajectory stops at the corridor's mouth.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

constexpr int kFrames = 130;
constexpr double kStep = 1.0;           // m a frame (10 m/s at 10 Hz)
constexpr double kCorridorStart = 40.0;  // x where the walls begin; the street lies behind

test::SyntheticScene street_then_corridor() {
  test::SyntheticScene scene = test::make_street_scene(5, 2.0 * kCorridorStart);
  scene.boxes.push_back({{kCorridorStart, 4.0, 0.0}, {600.0, 5.0, 12.0}});
  scene.boxes.push_back({{kCorridorStart, -5.0, 0.0}, {600.0, -4.0, 12.0}});
  return scene;
}

struct Drive {
  double end_x = 0.0;       // the odometry's last position along the corridor
  int degenerate = 0;       // frames judged degenerate
  int remapped = 0;         // frames whose solve left a direction at the prediction
};

Drive drive(double degeneracy_ratio) {
  const test::SyntheticScene scene = street_then_corridor();
  test::SweepParams sweep;
  sweep.max_range = 30.0;  // from x = 70 on, the street is out of range
  sweep.range_noise = 0.01;
  OdometryParams params;
  params.method = "gicp";
  params.solver.degeneracy_ratio = degeneracy_ratio;
  cpu::CpuBackend backend(2);
  Odometry odometry(backend, params);
  Drive d;
  for (int k = 0; k < kFrames; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(k * kStep, 0.0, 1.8);
    sweep.seed = uint32_t(k + 1);
    const FrameResult r = odometry.add_frame(test::scan_scene(scene, T, sweep), 0.1 * k);
    d.degenerate += r.health.verdict == FrameVerdict::kDegenerate;
    d.remapped += r.registration.remapped_directions > 0;
    d.end_x = r.T_world_frame.translation().x();
  }
  return d;
}

TEST(CorridorDrive, RemappingKeepsThePredictionWhereTheCorridorSaysNothing) {
  const double truth = (kFrames - 1) * kStep;
  const Drive on = drive(SolverParams{}.degeneracy_ratio);
  const Drive off = drive(0.0);
  std::printf("true travel %.1f m; remapping on: %.2f m (%d frames degenerate, %d remapped); off: %.2f m (%d, %d)\n",
              truth, on.end_x, on.degenerate, on.remapped, off.end_x, off.degenerate, off.remapped);
  EXPECT_GT(SolverParams{}.degeneracy_ratio, 0.0) << "remapping is on by default";
  EXPECT_GT(on.remapped, 40);
  EXPECT_EQ(off.remapped, 0);
  // Measured: 124.6 of 129 m on, 60.9 off. The velocity carried in is what the mouth of the corridor gave, where
  // the walls already weaken the travel's constraint: 3.4% short.
  EXPECT_NEAR(on.end_x, truth, 0.05 * truth);
  EXPECT_LT(off.end_x, truth - 30.0) << "the corridor stopped nothing: this test no longer tests remapping";
}

}  // namespace
}  // namespace canyon
