// Recovery (core/odometry/recovery.hpp) on the motion that breaks registration from a prediction: 2 Hz keyframes
// of a shaken, hand-held sensor (20-40 deg and 3-5 m between frames). A frame fails when its motion from the
// previous frame is more than 0.2 m or 2 deg off the truth, as issue 12 counts them.
#include <gtest/gtest.h>

#include "core/math/se3.hpp"
#include "core/odometry/frame_health.hpp"
#include "core/odometry/odometry.hpp"
#include "core/odometry/recovery.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/sim/sim_test_support.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

struct Drive {
  std::vector<FrameResult> frames;
  std::vector<Eigen::Isometry3d> truth;
  std::size_t failed = 0;  // frames off the truth by more than 0.2 m or 2 deg
};

Drive drive(const OdometryParams& params, std::size_t frames) {
  Simulation sim(test::handheld_two_hertz(Preset::kOpen, frames, 3));
  cpu::CpuBackend backend(2);
  Odometry odometry(backend, params);
  Drive d;
  for (std::size_t k = 0; k < frames; ++k) {
    const Frame f = sim.simulate_frame(k);
    d.frames.push_back(odometry.add_frame(f.cloud, sim.stamp(k)));
    d.truth.push_back(f.record.pose);
    if (k == 0) continue;
    const Eigen::Isometry3d error = (d.truth[k - 1].inverse() * d.truth[k]).inverse() *
                                    (d.frames[k - 1].T_world_frame.inverse() * d.frames[k].T_world_frame);
    const bool off = translation_norm(error) > 0.2 || rotation_angle(error) * 180.0 / M_PI > 2.0;
    d.failed += off ? 1 : 0;
    EXPECT_TRUE(d.frames[k].T_world_frame.matrix().allFinite());
  }
  return d;
}

std::size_t count(const Drive& d, FrameVerdict verdict) {
  std::size_t n = 0;
  for (const FrameResult& f : d.frames) n += f.health.verdict == verdict ? 1 : 0;
  return n;
}

constexpr std::size_t kFrames = 25;

TEST(SimRecovery, HandheldTwoHertzDriveLosesNoFrameWithRecoveryAndMostWithout) {
  OdometryParams params;
  params.method = "gicp";
  const Drive on = drive(params, kFrames);
  params.recovery.enabled = false;
  const Drive off = drive(params, kFrames);
  std::printf("gicp, %zu frames: %zu failed with recovery (%zu recovered), %zu without\n", kFrames, on.failed,
              count(on, FrameVerdict::kRecovered), off.failed);
  EXPECT_EQ(on.failed, 0u);
  EXPECT_EQ(count(on, FrameVerdict::kFailed), 0u);
  EXPECT_GT(count(on, FrameVerdict::kRecovered), 5u);
  EXPECT_GT(off.failed, kFrames / 2);
  for (const FrameResult& f : on.frames) {
    if (f.health.verdict != FrameVerdict::kRecovered) continue;
    EXPECT_GT(f.recovery.hypotheses, 0);
    EXPECT_FALSE(f.recovery.hypothesis.empty());
    EXPECT_EQ(f.health.reason.rfind("from " + f.recovery.hypothesis, 0), 0u) << f.health.reason;
  }
}

TEST(SimRecovery, VgicpAndScanToModelLoseNoFrameEither) {
  OdometryParams params;
  params.method = "vgicp";
  EXPECT_EQ(drive(params, kFrames).failed, 0u) << "vgicp";
  params.method = "gicp";
  params.scan_to_model = true;
  const Drive model = drive(params, kFrames);
  EXPECT_EQ(model.failed, 0u) << "gicp scan-to-model";
  // Only frames that passed their check entered the local map.
  for (const FrameResult& f : model.frames) {
    if (f.keyframe) EXPECT_NE(f.health.verdict, FrameVerdict::kFailed);
  }
}

// Canyon seed 1, frame 58 of the 60-frame 2 Hz drive: 16 deg of yaw from frame 57 after a turn of 18 deg the
// other way, so the nearest hypotheses of a 30 deg grid (travel at yaw 0 and -30) start 14-16 deg away, which
// the coarse alignment does not close. The 15 deg grid starts one within 1 deg (benchmarks/RESULTS.md, "A yaw
// every 15 deg").
TEST(SimRecovery, ATurnBetweenTheThirtyDegreeHypothesesIsFoundOnTheFifteenDegreeGrid) {
  Simulation sim(test::handheld_two_hertz(Preset::kCanyon, 60, 1));
  const Frame f56 = sim.simulate_frame(56), f57 = sim.simulate_frame(57), f58 = sim.simulate_frame(58);
  const Eigen::Isometry3d motion = f56.record.pose.inverse() * f57.record.pose;  // the last motion, exactly
  const Eigen::Isometry3d truth = f57.record.pose.inverse() * f58.record.pose;
  ASSERT_GT(rotation_angle(truth) * 180.0 / M_PI, 15.0);

  cpu::CpuBackend backend(2);
  OdometryParams params = defaults_for("gicp");
  params.robust_kernel = {RobustKernelType::kGemanMcClure, 1.0f};
  const FrameStep step(backend, params);
  const FrameOutcome target = step.run(f57.cloud, nullptr, Eigen::Isometry3d::Identity());
  const FrameOutcome source = step.run(f58.cloud, nullptr, Eigen::Isometry3d::Identity());
  const auto fine_target = step.target(*target.cloud);
  auto recover = [&](const RecoveryParams& recovery_params) {
    OdometryParams p = params;
    p.recovery = recovery_params;
    Recovery recovery(backend, p);
    recovery.set_target({{target.cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}});
    FrameResult candidate;
    candidate.points = source.points;
    return recovery.run(step, *fine_target, *source.cloud,
                        recovery_hypotheses(Eigen::Isometry3d::Identity(), motion, recovery_params),
                        [&](const RegistrationResult& r) {
                          candidate.registration = r;
                          return assess_frame(candidate, true, params.health).verdict != FrameVerdict::kFailed;
                        });
  };
  auto off = [&](const RecoveryOutcome& o) {
    const Eigen::Isometry3d e = truth.inverse() * o.registration.T_target_source;
    return translation_norm(e) > 0.2 || rotation_angle(e) * 180.0 / M_PI > 2.0;
  };
  const RecoveryOutcome fifteen = recover(RecoveryParams{});
  std::printf("15 deg grid: %s, %d tried; ", fifteen.hypothesis.c_str(), fifteen.tried);
  EXPECT_TRUE(fifteen.accepted) << fifteen.hypothesis;
  EXPECT_FALSE(off(fifteen)) << fifteen.hypothesis;
  RecoveryParams thirty;
  thirty.yaw_offsets_deg = {-60.0, -30.0, 30.0, 60.0};
  const RecoveryOutcome coarse_grid = recover(thirty);
  std::printf("30 deg grid: %s, %d tried, %s\n", coarse_grid.hypothesis.c_str(), coarse_grid.tried,
              coarse_grid.accepted ? "accepted" : "none accepted");
  EXPECT_TRUE(!coarse_grid.accepted || off(coarse_grid)) << "the 30 deg grid finds it too: " << coarse_grid.hypothesis;
}

}  // namespace
}  // namespace canyon::sim
