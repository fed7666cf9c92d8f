// Frames that go wrong do not end a run: a registration that diverges to a non-finite pose keeps the
// constant-velocity prediction, and frames missing between two stamps are guessed over.
#include <gtest/gtest.h>

#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

// The CPU backend, except that while `diverge` is set every linearisation is a unit H with a huge b: the
// Gauss-Newton step is finite (1e300) and its exponential is not.
class DivergingBackend final : public Backend {
 public:
  bool diverge = false;

  std::string name() const override { return "diverging"; }
  std::unique_ptr<BackendCloud> upload(const PointCloud& cloud) override { return cpu_.upload(cloud); }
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
  const test::SyntheticScene scene = test::make_street_scene(3);
  const auto scan_at = [&](double x) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(x, 0.0, 1.8);
    return test::scan_scene(scene, T);
  };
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
  EXPECT_EQ(diverged.registration.stop, "non-finite pose, kept the prediction");
  EXPECT_TRUE(diverged.T_world_frame.isApprox(good.T_world_frame * velocity, 1e-12));
  EXPECT_TRUE(diverged.registration.T_target_source.matrix().allFinite());

  backend.diverge = false;
  const FrameResult after = odometry.add_frame(scan_at(3.0), 0.3);
  EXPECT_TRUE(after.registration.converged);
  EXPECT_NEAR(after.T_world_frame.translation().x(), 3.0, 0.05);
  EXPECT_EQ(odometry.trajectory().size(), 4u);
}

// Stamps 0.1 s apart, then a gap of 0.3 s: the guess covers the three periods, and the motion per period
// stays the same, so the frame after the gap is guessed 1 m on again.
TEST(OdometryFailures, TheGuessSpansPeriodsWithoutAFrame) {
  const test::SyntheticScene scene = test::make_street_scene(3);
  const auto scan_at = [&](double x) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(x, 0.0, 1.8);
    return test::scan_scene(scene, T);
  };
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

}  // namespace
}  // namespace canyon
