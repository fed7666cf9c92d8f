// Recovery (core/odometry/recovery.hpp) on the motion that breaks registration from a prediction: 2 Hz keyframes
// of a shaken, hand-held sensor (20-40 deg and 3-5 m between frames). A frame fails when its motion from the
// previous frame is more than 0.2 m or 2 deg off the truth, as issue 12 counts them.
#include <gtest/gtest.h>

#include "core/math/se3.hpp"
#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

struct Drive {
  std::vector<FrameResult> frames;
  std::vector<Eigen::Isometry3d> truth;
  std::size_t failed = 0;  // frames off the truth by more than 0.2 m or 2 deg
};

Drive drive(const OdometryParams& params, std::size_t frames) {
  SimulationOptions options;
  options.preset = Preset::kOpen;
  options.frames = frames;
  options.seed = 3;
  options.stride = 5;
  options.handheld = true;
  options.distortion = false;
  Simulation sim(options);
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

}  // namespace
}  // namespace canyon::sim
