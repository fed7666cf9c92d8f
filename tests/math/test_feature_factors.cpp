// The LOAM family's point-to-line and point-to-plane factors (core/math/feature_factor.hpp) against
// closed forms and finite differences.
#include <gtest/gtest.h>

#include <random>

#include "core/math/feature_factor.hpp"
#include "core/math/se3.hpp"
#include "core/registration/feature_solver.hpp"

namespace canyon {
namespace {

Eigen::Vector3d ev(Vec3f v) { return {v.x, v.y, v.z}; }

// The residual of f at pose T * exp(dx), in double, with the point moved by the interpolated pose.
double residual_at(const FeatureFactor& f, const Eigen::Isometry3d& T, const Vector6d& dx) {
  const Eigen::Isometry3d Td = T * se3_exp(dx);
  const Eigen::AngleAxisd aa(Td.rotation());
  const double s = f.s;
  Eigen::Isometry3d Ts = Eigen::Isometry3d::Identity();
  Ts.linear() = Eigen::AngleAxisd(s * aa.angle(), aa.axis()).toRotationMatrix();
  Ts.translation() = s * Td.translation();
  const Eigen::Vector3d q = Ts * ev(f.point);
  if (f.kind == FeatureFactorKind::kPlane) return ev(f.a).dot(q) + f.b.x;
  const Eigen::Vector3d a = ev(f.a), b = ev(f.b);
  return (q - a).cross(q - b).norm() / (a - b).norm();
}

TEST(FeatureFactor, LineDistanceAndPlaneDistanceAreTheClosedForms) {
  const SweepPose identity = sweep_pose(Eigen::Isometry3d::Identity());
  FeatureFactor line{{1, 2, 3}, 1.0f, FeatureFactorKind::kLine, {0, 0, 0}, {0, 0, 5}};
  float r;
  Vec3f g;
  ASSERT_TRUE(feature_residual(line, apply(identity.T, line.point), r, g));
  EXPECT_NEAR(r, std::sqrt(5.0f), 1e-6);  // distance of (1,2,3) to the z axis
  EXPECT_NEAR(g.x, 1 / std::sqrt(5.0f), 1e-6);
  EXPECT_NEAR(g.z, 0.0f, 1e-6);
  FeatureFactor plane{{1, 2, 3}, 1.0f, FeatureFactorKind::kPlane, {0, 0, 1}, {-1, 0, 0}};
  ASSERT_TRUE(feature_residual(plane, plane.point, r, g));
  EXPECT_FLOAT_EQ(r, 2.0f);  // z = 3 against the plane z = 1
  // A point on its line has no gradient: no factor rather than a NaN.
  FeatureFactor on_line{{0, 0, 2}, 1.0f, FeatureFactorKind::kLine, {0, 0, 0}, {0, 0, 5}};
  EXPECT_FALSE(feature_residual(on_line, on_line.point, r, g));
}

TEST(FeatureFactor, InterpolatedPoseIsTheSweepFraction) {
  Eigen::Isometry3d T = se3_exp((Vector6d() << 0.01, -0.02, 0.15, 1.0, 0.2, -0.05).finished());
  const SweepPose pose = sweep_pose(T);
  const Rigidf end = interpolate_pose(pose, 1.0f), start = interpolate_pose(pose, 0.0f), half = interpolate_pose(pose, 0.5f);
  const Rigidf exact = to_rigidf(T);
  for (int i = 0; i < 9; ++i) {
    EXPECT_FLOAT_EQ(end.R.m[i], exact.R.m[i]);
    EXPECT_NEAR(start.R.m[i], i % 4 == 0 ? 1.0f : 0.0f, 1e-7);
  }
  EXPECT_FLOAT_EQ(start.t.x, 0.0f);
  EXPECT_FLOAT_EQ(half.t.x, 0.5f * exact.t.x);
  // Half the rotation twice is the rotation.
  Eigen::Matrix3f h;
  for (int i = 0; i < 9; ++i) h(i / 3, i % 3) = half.R.m[i];
  const Eigen::Matrix3f twice = h * h;
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(twice(i / 3, i % 3), exact.R.m[i], 1e-5);
}

TEST(FeatureFactor, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.0f, 1.0f);
  // A sweep's motion (1 m, 3 degrees): the interpolated Jacobian s J is first order in the sweep's rotation.
  const Eigen::Isometry3d sweep = se3_exp((Vector6d() << 0.002, 0.001, 0.05, 0.8, -0.3, 0.1).finished());
  const Eigen::Isometry3d rigid = se3_exp((Vector6d() << 0.02, 0.01, 0.3, 0.8, -0.3, 0.1).finished());
  for (float s : {1.0f, 0.5f}) {
    const Eigen::Isometry3d& T = s < 1.0f ? sweep : rigid;
    for (FeatureFactorKind kind : {FeatureFactorKind::kLine, FeatureFactorKind::kPlane}) {
      for (int trial = 0; trial < 20; ++trial) {
        FeatureFactor f{{10 * n(rng), 10 * n(rng), n(rng)}, s, kind, {n(rng), n(rng), n(rng)}, {n(rng), n(rng), n(rng)}};
        if (kind == FeatureFactorKind::kPlane) {
          const float len = std::sqrt(squared_norm(f.a));
          f.a = (1.0f / len) * f.a;
        }
        LinearSystem6 acc;
        clear(acc);
        accumulate_feature_factor(sweep_pose(T), f, FeatureCost{}, acc);
        ASSERT_EQ(acc.inliers, 1u);
        const double r = residual_at(f, T, Vector6d::Zero());
        EXPECT_NEAR(acc.error, r * r, 1e-3 * (1 + r * r));
        Vector6d numeric;
        for (int k = 0; k < 6; ++k) {
          Vector6d d = Vector6d::Zero();
          d(k) = 1e-5;
          numeric(k) = (residual_at(f, T, d) - residual_at(f, T, -d)) / 2e-5;
        }
        // b = J^T r, so J = b / r.
        const double tolerance = (s < 1.0f ? 0.03 : 1e-3) * (1 + numeric.cwiseAbs().maxCoeff());
        for (int k = 0; k < 6; ++k) {
          EXPECT_NEAR(acc.b[k] / r, numeric(k), tolerance) << "s " << s << " kind " << int(kind) << " k " << k;
        }
      }
    }
  }
}

TEST(FeatureFactor, LoamWeightsDropLargeResidualsAndScalePlanesByRange) {
  const FeatureCost loam{FeatureWeighting::kLoam, 1.8f, 0.0f};
  EXPECT_FLOAT_EQ(feature_weight(loam, FeatureFactorKind::kLine, 0.1f, 25.0f), 1.0f - 0.18f);
  EXPECT_FLOAT_EQ(feature_weight(loam, FeatureFactorKind::kPlane, 0.1f, 25.0f), 1.0f - 0.18f / 5.0f);
  EXPECT_EQ(feature_weight(loam, FeatureFactorKind::kLine, 0.6f, 25.0f), 0.0f);  // 1 - 1.08 < 0.1
  EXPECT_EQ(feature_weight(loam, FeatureFactorKind::kLine, 0.0f, 25.0f), 0.0f);  // d = 0 is dropped
  const FeatureCost huber{FeatureWeighting::kHuber, 0.0f, 0.1f};
  EXPECT_FLOAT_EQ(feature_weight(huber, FeatureFactorKind::kPlane, 0.05f, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(feature_weight(huber, FeatureFactorKind::kPlane, -0.4f, 1.0f), 0.25f);
}

}  // namespace
}  // namespace canyon
