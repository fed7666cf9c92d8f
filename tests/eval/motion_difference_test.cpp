#include "core/eval/motion_difference.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/types/error.hpp"
#include "tests/eval/trajectory_builders.hpp"

namespace canyon::eval {
namespace {

using test::rotation_z;
using test::trajectory_of;
using test::translation;

TEST(MotionDifference, PureTranslationIsItsLength) {
  EXPECT_NEAR(motion_difference_factor(translation(0.3, -1.2, 0.4)), 1.3, 1e-12);
}

TEST(MotionDifference, PureRotationIsItsAngle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -2, 2).normalized()).toRotationMatrix();
  EXPECT_NEAR(motion_difference_factor(T), 0.8, 1e-12);
}

TEST(MotionDifference, AScrewUsesRhoNotTheTranslation) {
  // A rotation theta about z with twist translation rho = (a, 0, h): t = V rho, where for an axis z
  // V = [[sin/theta, -(1 - cos)/theta, 0], [(1 - cos)/theta, sin/theta, 0], [0, 0, 1]].
  const double theta = 0.9, a = 1.5, h = 0.4;
  Eigen::Isometry3d T = rotation_z(theta);
  T.translation() = Eigen::Vector3d(a * std::sin(theta) / theta, a * (1.0 - std::cos(theta)) / theta, h);
  EXPECT_NEAR(motion_difference_factor(T), std::sqrt(theta * theta + a * a + h * h), 1e-12);
  // Using t directly would read less: |t| < |rho| on a curve.
  EXPECT_LT(std::sqrt(theta * theta + T.translation().squaredNorm()), std::sqrt(theta * theta + a * a + h * h) - 0.01);

  // Along the screw axis the translation is rho itself.
  Eigen::Isometry3d along = rotation_z(theta);
  along.translation() = Eigen::Vector3d(0, 0, h);
  EXPECT_NEAR(motion_difference_factor(along), std::hypot(theta, h), 1e-12);
}

TEST(MotionDifference, ATrajectoryGivesOneFactorPerConsecutivePair) {
  const Eigen::Isometry3d step = translation(1.0, 0, 0.2) * rotation_z(0.1);
  const Trajectory t = trajectory_of(6, [&](std::size_t k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < k; ++i) pose = pose * step;
    return pose;
  });
  const MotionDifference m = motion_difference(t);
  ASSERT_EQ(m.factors.size(), 5u);
  EXPECT_EQ(m.pairs.back(), (IndexPair{4, 5}));
  for (double f : m.factors) EXPECT_NEAR(f, motion_difference_factor(step), 1e-12);
  EXPECT_NEAR(m.twists[2](2), 0.1, 1e-12);  // phi_z
  EXPECT_NEAR(m.statistics.std, 0.0, 1e-12);
  EXPECT_THROW(motion_difference(trajectory_of(1, [](std::size_t) { return translation(0, 0, 0); })), InputError);
}

}  // namespace
}  // namespace canyon::eval
