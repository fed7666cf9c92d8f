// Hard motion for the recovery work: 2 Hz keyframes (--stride 5) of a shaky, hand-held sensor
// (--handheld). The keyframes lie 0.5 s apart, their ground truth is the shaken pose itself, consecutive
// keyframes turn by the 20-50 degrees that break scan-to-scan registration, and the shake is smooth.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/io/sequence.hpp"
#include "core/math/se3.hpp"
#include "tests/sim/sim_test_support.hpp"
#include "tests/support/test_data.hpp"
#include "tools/sim/handheld_motion.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

SimulationOptions hard_motion(const std::filesystem::path& out) {
  SimulationOptions options = test::handheld_two_hertz(Preset::kOpen, 16, 4);
  options.output = out;
  return options;
}

TEST(HardMotion, StrideKeepsEveryFifthSweepAndTheShakeTurnsKeyframesByTensOfDegrees) {
  const auto root = canyon::test::temp_dir("sim_hard_motion");
  run_simulation(hard_motion(root));
  const Sequence seq = open_sequence(root);
  ASSERT_EQ(seq.scans.size(), 16u);
  ASSERT_TRUE(seq.ground_truth.has_value());
  double largest = 0.0, smallest = 180.0;
  for (std::size_t k = 0; k + 1 < seq.scans.size(); ++k) {
    EXPECT_NEAR(seq.stamps[k + 1] - seq.stamps[k], 0.5, 1e-9);
    const double deg = rotation_angle(seq.ground_truth->poses[k].inverse() * seq.ground_truth->poses[k + 1]) * 180 / M_PI;
    largest = std::max(largest, deg);
    smallest = std::min(smallest, deg);
  }
  std::printf("rotation between 2 Hz keyframes: %.1f to %.1f deg\n", smallest, largest);
  EXPECT_GT(largest, 20.0);
  EXPECT_LT(largest, 60.0);
}

TEST(HardMotion, GroundTruthIsTheShakenPoseAndTheShakeIsSmooth) {
  Simulation simulation(hard_motion(canyon::test::temp_dir("sim_hard_motion_truth")));
  const auto& ego = dynamic_cast<const HandheldEgo&>(simulation.ego());
  double peak_rate = 0.0;
  for (std::size_t k = 0; k < simulation.frames(); ++k) {
    const double t = simulation.stamp(k);
    EXPECT_NEAR(t - simulation.stamp(0), 0.5 * double(k), 1e-9);
    // A 1 ms finite difference: the rate stays within what a hand does (< 120 deg/s about any axis).
    const Eigen::Vector3d rate = (ego.angles(t + 1e-3) - ego.angles(t)) / 1e-3 * 180.0 / M_PI;
    peak_rate = std::max(peak_rate, rate.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(peak_rate, 20.0);
  EXPECT_LT(peak_rate, 120.0);
  std::printf("peak shake rate over the keyframes: %.1f deg/s\n", peak_rate);
  const Frame f = simulation.simulate_frame(3);
  EXPECT_TRUE(f.record.pose.isApprox(ego.pose(simulation.stamp(3)), 1e-12));
}

}  // namespace
}  // namespace canyon::sim
