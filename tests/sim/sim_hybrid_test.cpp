// hybrid, the paper's coarse-to-fine proposal (Sec. V): VGICP against the local map, and where a frame fails or is
// degenerate from the constant-velocity guess, A-LOAM's scan-to-scan motion on LIO-Mapping's features predicts it
// again (core/odometry/feature_motion.hpp). On the drive that broke every other configuration it loses no frame,
// and on a 10 Hz drive with traffic and motion distortion its frame-to-frame error is below vgicp's and A-LOAM's.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/se3.hpp"
#include "core/odometry/feature_motion.hpp"
#include "core/odometry/odometry.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/sim/sim_test_support.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

struct Drive {
  std::vector<FrameResult> frames;
  std::size_t failed = 0;  // frames whose motion from the previous one is > 0.2 m or 2 deg off the truth
  double rpe_rmse = 0.0;   // m, of the frame-to-frame translation errors
};

// Frames [first, options.frames) of the simulation.
Drive drive(const SimulationOptions& options, const OdometryParams& params, std::size_t first = 0) {
  Simulation sim(options);
  cpu::CpuBackend backend(2);
  Odometry odometry(backend, params);
  Drive d;
  std::vector<Eigen::Isometry3d> truth;
  double sum = 0.0;
  for (std::size_t i = first; i < options.frames; ++i) {
    const Frame f = sim.simulate_frame(i);
    d.frames.push_back(odometry.add_frame(f.cloud, sim.stamp(i)));
    truth.push_back(f.record.pose);
    const std::size_t k = i - first;
    EXPECT_TRUE(d.frames[k].T_world_frame.matrix().allFinite());
    if (k == 0) continue;
    const Eigen::Isometry3d error = (truth[k - 1].inverse() * truth[k]).inverse() *
                                    (d.frames[k - 1].T_world_frame.inverse() * d.frames[k].T_world_frame);
    d.failed += translation_norm(error) > 0.2 || rotation_angle(error) * 180.0 / M_PI > 2.0 ? 1 : 0;
    sum += translation_norm(error) * translation_norm(error);
  }
  d.rpe_rmse = std::sqrt(sum / double(d.frames.size() - 1));
  return d;
}

TEST(SimHybrid, TheRegistryEntryIsVgicpWithAFeatureWiseCoarseStep) {
  const Method& hybrid = find_method("hybrid");
  EXPECT_TRUE(is_point_wise(hybrid));
  EXPECT_EQ(hybrid.target, find_method("vgicp").target);
  EXPECT_EQ(hybrid.factor, find_method("vgicp").factor);
  EXPECT_EQ(find_method(hybrid.coarse).family, MethodFamily::kFeatureWise);
  const OdometryParams p = defaults_for("hybrid");
  EXPECT_TRUE(p.scan_to_model);
  EXPECT_TRUE(p.deskew);
  EXPECT_EQ(p.robust_kernel.type, RobustKernelType::kHuber);
  EXPECT_EQ(defaults_for("vgicp").scan_to_model, OdometryParams{}.scan_to_model);
}

// The coarse step keeps the scans it was not asked about as they came: an estimate against such a scan extracts
// its features then, and finds the very motion it finds when they were extracted with the scan's own estimate.
TEST(SimHybrid, TheCoarseStepExtractsAKeptScanOnlyWhenAnEstimateNeedsIt) {
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = 3;
  options.seed = 2;
  options.distortion = false;
  Simulation sim(options);
  const Frame f0 = sim.simulate_frame(0), f1 = sim.simulate_frame(1);
  cpu::CpuBackend backend(2);
  const std::string variant = find_method("hybrid").coarse;
  const LoamParams loam = defaults_for("hybrid").loam;
  FeatureMotion eager(backend, variant, loam), lazy(backend, variant, loam);
  eager.estimate(f0.cloud, Eigen::Isometry3d::Identity());
  eager.advance(f0.cloud);
  lazy.advance(f0.cloud);
  const MotionEstimate a = eager.estimate(f1.cloud, Eigen::Isometry3d::Identity());
  const MotionEstimate b = lazy.estimate(f1.cloud, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(a.matched) << a.stop;
  ASSERT_TRUE(b.matched) << b.stop;
  EXPECT_EQ(a.motion.matrix(), b.motion.matrix());
  const Eigen::Isometry3d error = (f0.record.pose.inverse() * f1.record.pose).inverse() * b.motion;
  EXPECT_LT(translation_norm(error), 0.05);
  EXPECT_LT(rotation_angle(error) * 180.0 / M_PI, 0.5);
}

// 2 Hz keyframes of a shaken, hand-held sensor in the canyon (seed 1: 20-50 deg between frames): frame 51's
// turn is mostly roll and pitch, which only the tilted hypotheses of recovery reach. The sweeps
// are simulated rigid, so deskew is off, as for every method on them.
TEST(SimHybrid, HandheldTwoHertzCanyonDriveLosesNoFrame) {
  const SimulationOptions options = test::handheld_two_hertz(Preset::kCanyon, 60, 1);
  OdometryParams params = defaults_for("hybrid");
  params.deskew = false;
  const Drive d = drive(options, params);
  std::size_t coarse = 0, saved = 0;
  for (const FrameResult& f : d.frames) {
    coarse += f.odometry_stop.empty() ? 0 : 1;
    saved += f.health.reason.rfind("from the feature-wise motion", 0) == 0 ? 1 : 0;
  }
  std::printf("hybrid, canyon seed 1 at 2 Hz: %zu of %zu frames failed; the coarse step ran on %zu and saved %zu\n",
              d.failed, d.frames.size() - 1, coarse, saved);
  EXPECT_EQ(d.failed, 0u);
  // The coarse step runs only where the constant-velocity guess failed or was degenerate (most frames at 2 Hz);
  // measured: it ran on 45 and 11 frames passed from its motion without recovery.
  EXPECT_GT(coarse, d.frames.size() / 2);
  EXPECT_GE(saved, 5u);
  for (const FrameResult& f : d.frames) EXPECT_NE(f.health.verdict, FrameVerdict::kFailed) << f.index;
}

// 10 Hz, traffic moving, each sweep distorted by the motion: hybrid's defaults (deskew, scan-to-model, Huber)
// against vgicp's and A-LOAM's own.
TEST(SimHybrid, TenHertzCanyonDriveWithTrafficBeatsVgicpAndAloam) {
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = 50;
  options.seed = 4;
  const Drive hybrid = drive(options, defaults_for("hybrid"));
  const Drive vgicp = drive(options, defaults_for("vgicp"));
  const Drive aloam = drive(options, defaults_for("aloam"));
  std::printf("canyon seed 4, 10 Hz, frame-to-frame translation rmse: hybrid %.4f m, vgicp %.4f m, aloam %.4f m\n",
              hybrid.rpe_rmse, vgicp.rpe_rmse, aloam.rpe_rmse);
  EXPECT_EQ(hybrid.failed, 0u);
  // Measured 10.0, 14.5 and 12.4 mm; over 200 frames of the drive `canyon simulate` writes for this seed (a
  // longer drive, hence another route), 3.7, 14.3 and 11.0 mm (benchmarks/RESULTS.md).
  EXPECT_LT(hybrid.rpe_rmse, 0.8 * vgicp.rpe_rmse);
  EXPECT_LT(hybrid.rpe_rmse, 0.85 * aloam.rpe_rmse);
}

}  // namespace
}  // namespace canyon::sim
