// The hypotheses recovery starts from, and Recovery::run on a pair whose prediction is far outside G-ICP's basin.
#include <gtest/gtest.h>

#include "core/math/se3.hpp"
#include "core/odometry/recovery.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

Eigen::Isometry3d pose(double yaw_deg, double x, double y) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

TEST(RecoveryHypotheses, ZeroMotionThePredictionAndItsTravelAtEachYawAndTilt) {
  RecoveryParams params;
  params.yaw_offsets_deg = {-30.0, 45.0};
  params.tilt_offsets_deg = {-15.0};
  const Eigen::Isometry3d last = pose(10.0, 1.0, 2.0);
  const Eigen::Isometry3d motion = pose(25.0, 3.0, 0.5);
  const std::vector<Hypothesis> h = recovery_hypotheses(last, motion, params);
  ASSERT_EQ(h.size(), 7u);
  EXPECT_EQ(h[0].name, "zero motion");
  EXPECT_TRUE(h[0].T_target_frame.isApprox(last));
  EXPECT_EQ(h[1].name, "prediction");
  EXPECT_TRUE(h[1].T_target_frame.isApprox(last * motion));
  const char* names[] = {"travel, yaw +0 deg", "travel, yaw -30 deg", "travel, yaw +45 deg"};
  const double yaws[] = {0.0, -30.0, 45.0};
  // The travel keeps its direction in the world: the last motion's translation with that motion's turn undone
  // (a shaken sensor turns without the vehicle turning), i.e. (3, 0.5) turned by -25 deg.
  const Eigen::Vector3d travel = Eigen::AngleAxisd(-25.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                                 Eigen::Vector3d(3.0, 0.5, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(h[std::size_t(2 + i)].name, names[i]);
    EXPECT_TRUE(h[std::size_t(2 + i)].T_target_frame.isApprox(last * pose(yaws[i], travel.x(), travel.y()), 1e-12))
        << names[i];
  }
  // The same travel, rolled (about the sensor's x) and pitched (about its y).
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  const char* tilts[] = {"travel, roll -15 deg", "travel, pitch -15 deg"};
  for (int i = 0; i < 2; ++i) {
    Eigen::Isometry3d tilted = Eigen::Isometry3d::Identity();
    tilted.linear() = Eigen::AngleAxisd(-15.0 * M_PI / 180.0, axes[i]).toRotationMatrix();
    tilted.translation() = Eigen::Vector3d(travel.x(), travel.y(), 0.0);
    EXPECT_EQ(h[std::size_t(5 + i)].name, tilts[i]);
    EXPECT_TRUE(h[std::size_t(5 + i)].T_target_frame.isApprox(last * tilted, 1e-12)) << tilts[i];
  }
}

// The sensor turned by 35 deg and moved 3 m between the scans: G-ICP from zero motion ends metres away, recovery
// (from the travel at yaw +30) where G-ICP from the truth itself ends.
TEST(Recovery, FindsATurnFarOutsideGicpsBasin) {
  const test::SyntheticScene scene = test::make_street_scene(7);
  const Eigen::Isometry3d T_world_target = pose(0.0, 40.0, 0.0);
  const Eigen::Isometry3d truth = pose(35.0, 3.0, 0.4);
  cpu::CpuBackend backend(2);
  OdometryParams params;
  params.method = "gicp";
  const FrameStep step(backend, params);
  FrameOutcome target = step.run(test::scan_scene(scene, T_world_target), nullptr, Eigen::Isometry3d::Identity());
  FrameOutcome source = step.run(test::scan_scene(scene, T_world_target * truth), nullptr, Eigen::Isometry3d::Identity());
  const auto fine_target = step.target(*target.cloud);
  // The method's own minimum near the truth (no remapping: the truth is no prediction to hold).
  const Eigen::Isometry3d best = step.align_from_hypothesis(*fine_target, *source.cloud, truth).T_target_source;
  const auto off = [&](const RegistrationResult& r, double meters, double deg) {
    const Eigen::Isometry3d e = best.inverse() * r.T_target_source;
    return translation_norm(e) > meters || rotation_angle(e) * 180.0 / M_PI > deg;
  };
  ASSERT_TRUE(off(step.align(*fine_target, *source.cloud, Eigen::Isometry3d::Identity()), 1.0, 5.0))
      << "the pair no longer needs recovery";

  Recovery recovery(backend, params);
  recovery.set_target({{target.cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}});
  const auto hypotheses = recovery_hypotheses(Eigen::Isometry3d::Identity(), pose(0.0, 3.0, 0.0), params.recovery);
  const RecoveryOutcome outcome = recovery.run(step, *fine_target, *source.cloud, hypotheses,
                                               [&](const RegistrationResult& r) { return r.converged; });
  EXPECT_FALSE(off(outcome.registration, 0.005, 0.05));
  EXPECT_EQ(outcome.hypothesis, "travel, yaw +30 deg");
  EXPECT_GE(outcome.tried, 1);
}

}  // namespace
}  // namespace canyon
