// Frames that go wrong do not end a run: a registration that diverges to a non-finite pose keeps the
// constant-velocity prediction, and run_sequence skips a scan it cannot use (unless strict).
#include <gtest/gtest.h>

#include "core/io/scan_io.hpp"
#include "core/odometry/odometry.hpp"
#include "core/odometry/run_sequence.hpp"
#include "core/types/error.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_scene.hpp"
#include "tests/support/synthetic_sequence.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

// A sweep of street scene 3 from x metres along the street, 1.8 m up.
PointCloud scan_at(double x) {
  static const test::SyntheticScene scene = test::make_street_scene(3);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, 0.0, 1.8);
  return test::scan_scene(scene, T);
}

// The CPU backend, except that while `diverge` is set every linearisation is a unit H with a huge b: the
// Gauss-Newton step is finite (1e300) and its exponential is not.
class DivergingBackend final : public Backend {
 public:
  bool diverge = false;

  std::string name() const override { return "diverging"; }
  std::unique_ptr<BackendCloud> upload(const PointCloud& cloud) override { return cpu_.upload(cloud); }
  std::unique_ptr<BackendCloud> upload_sweep(const PointCloud& sweep) override { return cpu_.upload_sweep(sweep); }
  std::unique_ptr<BackendCloud> deskew(const BackendCloud& sweep, const DeskewTable& table) override {
    return cpu_.deskew(sweep, table);
  }
  PointCloud download(const BackendCloud& cloud) override { return cpu_.download(cloud); }
  std::unique_ptr<BackendCloud> downsample(const BackendCloud& cloud, const DownsampleParams& params) override {
    return cpu_.downsample(cloud, params);
  }
  void estimate_covariances(BackendCloud& cloud, const CovarianceParams& params) override {
    cpu_.estimate_covariances(cloud, params);
  }
  std::unique_ptr<BackendTarget> build_target(const std::vector<TargetPart>& parts,
                                              const TargetParams& params) override {
    return cpu_.build_target(parts, params);
  }
  LinearSystem6 linearize(const BackendTarget& target, const BackendCloud& source, const Rigidf& T,
                          const CorrespondenceParams& params) override {
    if (!diverge) return cpu_.linearize(target, source, T, params);
    LinearSystem6 s;
    clear(s);
    for (int i = 0; i < 6; ++i) {
      s.H[sym6_index(i, i)] = 1.0;
      s.b[i] = 1e300;
    }
    s.error = 1.0;
    s.inliers = 1000;
    return s;
  }

 private:
  cpu::CpuBackend cpu_{2};
};

TEST(OdometryFailures, ANonFinitePoseKeepsThePredictionAndTheRunGoesOn) {
  DivergingBackend backend;
  OdometryParams params;
  params.method = "gicp";
  Odometry odometry(backend, params);
  odometry.add_frame(scan_at(0.0), 0.0);
  const FrameResult good = odometry.add_frame(scan_at(1.0), 0.1);
  ASSERT_TRUE(good.registration.converged);
  const Eigen::Isometry3d velocity = odometry.trajectory().poses[0].inverse() * good.T_world_frame;

  backend.diverge = true;
  const FrameResult diverged = odometry.add_frame(scan_at(2.0), 0.2);
  EXPECT_FALSE(diverged.registration.converged);
  EXPECT_EQ(diverged.registration.stop, "non-finite pose");
  EXPECT_EQ(diverged.health.verdict, FrameVerdict::kFailed);
  EXPECT_NE(diverged.health.reason.find("kept the prediction"), std::string::npos) << diverged.health.reason;
  EXPECT_GT(diverged.recovery.hypotheses, 0);  // recovery ran, and diverged as well
  EXPECT_TRUE(diverged.T_world_frame.isApprox(good.T_world_frame * velocity, 1e-12));
  EXPECT_TRUE(diverged.registration.T_target_source.matrix().allFinite());

  backend.diverge = false;
  const FrameResult after = odometry.add_frame(scan_at(3.0), 0.3);
  EXPECT_TRUE(after.registration.converged);
  EXPECT_NEAR(after.T_world_frame.translation().x(), 3.0, 0.05);
  EXPECT_EQ(odometry.trajectory().size(), 4u);
}

// Two failures in a row: the track is lost, and the second failed frame, at its predicted pose, becomes the
// target that the next frame registers to.
TEST(OdometryFailures, TheSecondFailureInARowRestartsTheTrackFromIt) {
  DivergingBackend backend;
  OdometryParams params;
  params.method = "gicp";
  Odometry odometry(backend, params);
  odometry.add_frame(scan_at(0.0), 0.0);
  odometry.add_frame(scan_at(1.0), 0.1);
  backend.diverge = true;
  const FrameResult first = odometry.add_frame(scan_at(2.0), 0.2);
  const FrameResult second = odometry.add_frame(scan_at(3.0), 0.3);
  EXPECT_EQ(first.health.verdict, FrameVerdict::kFailed);
  EXPECT_FALSE(first.keyframe);
  EXPECT_EQ(first.health.reason.find("restarts"), std::string::npos) << first.health.reason;
  EXPECT_EQ(second.health.verdict, FrameVerdict::kFailed);
  EXPECT_TRUE(second.keyframe);
  EXPECT_NE(second.health.reason.find("the track restarts from it"), std::string::npos) << second.health.reason;
  backend.diverge = false;
  const FrameResult after = odometry.add_frame(scan_at(4.0), 0.4);
  EXPECT_EQ(after.health.verdict, FrameVerdict::kOk) << after.health.reason;
  EXPECT_NEAR((second.T_world_frame.inverse() * after.T_world_frame).translation().x(), 1.0, 0.05);
}

// Stamps 0.1 s apart, then a gap of 0.3 s: the guess covers the three periods, and the motion per period
// stays the same, so the frame after the gap is guessed 1 m on again.
TEST(OdometryFailures, TheGuessSpansPeriodsWithoutAFrame) {
  cpu::CpuBackend backend(2);
  Odometry odometry(backend, OdometryParams{});
  odometry.add_frame(scan_at(0.0), 0.0);
  odometry.add_frame(scan_at(1.0), 0.1);
  const FrameResult after_gap = odometry.add_frame(scan_at(4.0), 0.4);
  EXPECT_TRUE(after_gap.registration.converged);
  EXPECT_NEAR(after_gap.T_world_frame.translation().x(), 4.0, 0.02);
  EXPECT_NEAR(after_gap.registration.T_target_source.translation().x(), 3.0, 0.02);
  const FrameResult next = odometry.add_frame(scan_at(5.0), 0.5);
  EXPECT_NEAR(next.T_world_frame.translation().x(), 5.0, 0.02);
}

// A street of 6 scans, 1 m apart: scan 2 truncated, scan 3 every point (0, 0, 0), scan 4 an empty file.
Sequence damaged_sequence() {
  const auto dir = test::temp_dir("odometry_damaged");
  test::write_street_sequence(dir, 6);
  const auto truncated = dir / "scans/000002.pcd";
  std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) / 2);
  PointCloud zeros;
  zeros.points.assign(1000, {0.0f, 0.0f, 0.0f});
  write_scan(dir / "scans/000003.pcd", zeros);
  std::filesystem::resize_file(dir / "scans/000004.pcd", 0);
  return open_sequence(dir);
}

TEST(OdometryFailures, UnusableScansAreSkippedAndTheRunGoesOn) {
  const Sequence sequence = damaged_sequence();
  cpu::CpuBackend backend(2);
  std::vector<std::size_t> reported;
  RunOptions options;
  options.on_skip = [&](const SkippedFrame& s) { reported.push_back(s.index); };
  const SequenceRun run = run_sequence(sequence, backend, OdometryParams{}, options);
  EXPECT_EQ(reported, (std::vector<std::size_t>{2, 3, 4}));
  ASSERT_EQ(run.skipped.size(), 3u);
  for (const SkippedFrame& s : run.skipped) {
    EXPECT_EQ(s.frame, sequence.scans[s.index].string());
    EXPECT_NE(s.reason.find(s.frame), std::string::npos) << s.reason;
  }
  EXPECT_NE(run.skipped[1].reason.find("scan has 0 points"), std::string::npos) << run.skipped[1].reason;
  ASSERT_EQ(run.frames.size(), 3u);
  EXPECT_EQ(run.frames[2].index, 5u);
  ASSERT_EQ(run.trajectory.size(), 3u);
  // Scan 5 is registered to scan 1, 4 m back, from the last motion extrapolated over the 4 periods between.
  EXPECT_NEAR(run.trajectory.poses[2].translation().x(), 5.0, 0.05);
}

TEST(OdometryFailures, StrictStopsAtTheFirstUnusableScan) {
  const Sequence sequence = damaged_sequence();
  cpu::CpuBackend backend(2);
  RunOptions options;
  options.strict = true;
  std::size_t frames = 0;
  options.on_frame = [&](const FrameResult&) { ++frames; };
  try {
    run_sequence(sequence, backend, OdometryParams{}, options);
    ADD_FAILURE() << "a truncated scan was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000002.pcd"), std::string::npos) << e.what();
  }
  EXPECT_EQ(frames, 2u);
}

}  // namespace
}  // namespace canyon
