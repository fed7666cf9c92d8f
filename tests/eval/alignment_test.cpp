#include "core/eval/alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/ape.hpp"
#include "core/eval/rpe.hpp"
#include "core/types/error.hpp"
#include "tests/eval/trajectory_builders.hpp"

namespace canyon::eval {
namespace {

using test::rotation_z;
using test::trajectory_of;
using test::translation;

// A curved, climbing path, so the positions span three dimensions.
const Trajectory kReference = trajectory_of(20, [](std::size_t k) {
  const double s = double(k);
  return translation(10.0 * std::cos(0.2 * s), 10.0 * std::sin(0.2 * s), 0.1 * s) * rotation_z(0.2 * s);
});

Eigen::Isometry3d offset() {
  Eigen::Isometry3d G = Eigen::Isometry3d::Identity();
  G.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  G.translation() = Eigen::Vector3d(5, -3, 2);
  return G;
}

Trajectory moved(const Trajectory& t, const Eigen::Isometry3d& G, double scale = 1.0) {
  Trajectory out = t;
  for (Eigen::Isometry3d& pose : out.poses) {
    pose = G * pose;
    pose.translation() *= scale;
  }
  return out;
}

TEST(Alignment, Se3RecoversARigidOffset) {
  const Alignment a = align_trajectory(moved(kReference, offset()), kReference, AlignmentMode::kSe3);
  EXPECT_TRUE(a.transform.rotation.isApprox(offset().linear().transpose(), 1e-12));
  EXPECT_DOUBLE_EQ(a.transform.scale, 1.0);
  EXPECT_LT(absolute_pose_error(kReference, a.aligned).statistics.max, 1e-12);
  EXPECT_LT(absolute_pose_error(kReference, a.aligned, PoseRelation::kAngleRad).statistics.max, 1e-7);
}

TEST(Alignment, Sim3AndScaleRecoverTheScale) {
  const Alignment sim3 = align_trajectory(moved(kReference, offset(), 2.5), kReference, AlignmentMode::kSim3);
  EXPECT_NEAR(sim3.transform.scale, 1.0 / 2.5, 1e-12);
  EXPECT_LT(absolute_pose_error(kReference, sim3.aligned).statistics.max, 1e-11);

  const Alignment scale = align_trajectory(moved(kReference, Eigen::Isometry3d::Identity(), 0.5), kReference,
                                           AlignmentMode::kScale);
  EXPECT_NEAR(scale.transform.scale, 2.0, 1e-12);
  EXPECT_TRUE(scale.transform.rotation.isIdentity());
  EXPECT_LT(absolute_pose_error(kReference, scale.aligned).statistics.max, 1e-12);
}

TEST(Alignment, ScaleIsTheOnlyAlignmentThatChangesRpe) {
  const Trajectory estimate = moved(kReference, offset(), 1.2);
  const double unaligned = relative_pose_error(kReference, estimate).statistics.rmse;
  const double rigid = relative_pose_error(kReference, align_trajectory(estimate, kReference, AlignmentMode::kSe3).aligned)
                           .statistics.rmse;
  EXPECT_NEAR(rigid, unaligned, 1e-12);
  EXPECT_LT(relative_pose_error(kReference, align_trajectory(estimate, kReference, AlignmentMode::kSim3).aligned)
                .statistics.rmse,
            1e-12);
}

TEST(Alignment, OriginMakesTheFirstPosesCoincide) {
  // The estimate drifts sideways by 0.1 m a frame on top of a rigid offset; after origin alignment,
  // APE_k = 0.1 k exactly.
  const Trajectory line = trajectory_of(6, [](std::size_t k) { return translation(double(k), 0, 0); });
  const Trajectory drifting =
      trajectory_of(6, [](std::size_t k) { return offset() * translation(double(k), 0.1 * double(k), 0); });
  const Alignment a = align_trajectory(drifting, line, AlignmentMode::kOrigin);
  const MetricResult ape = absolute_pose_error(line, a.aligned);
  for (std::size_t k = 0; k < ape.errors.size(); ++k) EXPECT_NEAR(ape.errors[k], 0.1 * double(k), 1e-12);
  EXPECT_TRUE(a.transform.rotation.isApprox(offset().linear().transpose(), 1e-12));
}

TEST(Alignment, NToAlignFitsOnlyTheFirstPoses) {
  Trajectory estimate = kReference;
  for (std::size_t k = 10; k < estimate.size(); ++k) estimate.poses[k].translation().z() += 1.0;
  const MetricResult partial =
      absolute_pose_error(kReference, align_trajectory(estimate, kReference, AlignmentMode::kSe3, 10).aligned);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(partial.errors[k], 0.0, 1e-12);
  for (std::size_t k = 10; k < 20; ++k) EXPECT_NEAR(partial.errors[k], 1.0, 1e-12);
  EXPECT_THROW(align_trajectory(estimate, kReference, AlignmentMode::kSe3, 21), InputError);
}

TEST(Alignment, DegenerateOrMismatchedInputsAreErrors) {
  const Trajectory still = trajectory_of(5, [](std::size_t) { return translation(1, 2, 3); });
  EXPECT_THROW(align_trajectory(still, still, AlignmentMode::kSe3), InputError);
  const Trajectory line = trajectory_of(5, [](std::size_t k) { return translation(double(k), 0, 0); });
  EXPECT_THROW(align_trajectory(line, line, AlignmentMode::kSim3), InputError);  // collinear: rank 1
  EXPECT_THROW(align_trajectory(line, kReference, AlignmentMode::kSe3), InputError);
  EXPECT_THROW(umeyama_alignment(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0), false), InputError);
}

}  // namespace
}  // namespace canyon::eval
