// RPE and APE on hand-built trajectories whose errors have closed forms, for the relations evo's
// reference numbers do not cover.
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

constexpr double kAlpha = 0.02;  // rad of extra heading the estimate picks up each frame

// The reference drives 1 m per frame along x; the estimate has the same positions but turns by kAlpha
// a frame. For a pair (i, j): E = [Rz((j - i) alpha) | (j - i)(Rz(-i alpha) x - x)].
const Trajectory kReference = trajectory_of(9, [](std::size_t k) { return translation(double(k), 0, 0); });
const Trajectory kEstimate =
    trajectory_of(9, [](std::size_t k) { return translation(double(k), 0, 0) * rotation_z(double(k) * kAlpha); });

double expected_translation(std::size_t i, std::size_t j) { return double(j - i) * 2.0 * std::sin(double(i) * kAlpha / 2.0); }
double expected_angle(std::size_t i, std::size_t j) { return double(j - i) * kAlpha; }
// ||R - I||_F = sqrt(4 - 4 cos(theta)) for a rotation by theta.
double expected_rot_part(std::size_t i, std::size_t j) { return std::sqrt(4.0 - 4.0 * std::cos(expected_angle(i, j))); }

RpeOptions rpe_with(PoseRelation relation, double delta) {
  RpeOptions o;
  o.relation = relation;
  o.pairs.delta = delta;
  return o;
}

TEST(PoseError, RpeRelationsOverTwoFramePairs) {
  const IndexPairs pairs{{0, 2}, {2, 4}, {4, 6}, {6, 8}};
  const MetricResult trans = relative_pose_error(kReference, kEstimate, rpe_with(PoseRelation::kTranslationPart, 2));
  const MetricResult rot = relative_pose_error(kReference, kEstimate, rpe_with(PoseRelation::kRotationPart, 2));
  const MetricResult full = relative_pose_error(kReference, kEstimate, rpe_with(PoseRelation::kFull, 2));
  const MetricResult deg = relative_pose_error(kReference, kEstimate, rpe_with(PoseRelation::kAngleDeg, 2));
  const MetricResult rad = relative_pose_error(kReference, kEstimate, rpe_with(PoseRelation::kAngleRad, 2));
  ASSERT_EQ(trans.pairs, pairs);
  ASSERT_EQ(full.pairs, pairs);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    EXPECT_NEAR(trans.errors[k], expected_translation(i, j), 1e-12);
    EXPECT_NEAR(rot.errors[k], expected_rot_part(i, j), 1e-12);
    EXPECT_NEAR(full.errors[k], std::hypot(expected_rot_part(i, j), expected_translation(i, j)), 1e-12);
    EXPECT_NEAR(rad.errors[k], expected_angle(i, j), 1e-12);
    EXPECT_NEAR(deg.errors[k], expected_angle(i, j) * 180.0 / M_PI, 1e-10);
  }
  EXPECT_EQ(trans.statistics.count, 4u);
  EXPECT_DOUBLE_EQ(trans.statistics.max, expected_translation(6, 8));
}

TEST(PoseError, RpePointDistanceComparesHowFarEachTrajectoryMoved) {
  const Trajectory faster = trajectory_of(9, [](std::size_t k) { return translation(1.1 * double(k), 0, 0); });
  const MetricResult r = relative_pose_error(kReference, faster, rpe_with(PoseRelation::kPointDistance, 3));
  ASSERT_EQ(r.errors.size(), 2u);
  for (double e : r.errors) EXPECT_NEAR(e, 0.3, 1e-12);
}

TEST(PoseError, RpePairsCanComeFromTheReference) {
  const Trajectory faster = trajectory_of(9, [](std::size_t k) { return translation(2.0 * double(k), 0, 0); });
  RpeOptions o;
  o.pairs.delta = 3;
  o.pairs.unit = DeltaUnit::kMeters;
  EXPECT_EQ(relative_pose_error(kReference, faster, o).pairs, (IndexPairs{{2, 4}, {4, 6}, {6, 8}}));
  o.pairs_from_reference = true;
  const MetricResult r = relative_pose_error(kReference, faster, o);
  EXPECT_EQ(r.pairs, (IndexPairs{{3, 6}}));
  EXPECT_NEAR(r.errors[0], 3.0, 1e-12);  // the estimate went 6 m where the reference went 3 m
}

TEST(PoseError, ApeRelationsOfAConstantHeadingOffset) {
  const double beta = 0.3;
  const Trajectory reference = trajectory_of(5, [](std::size_t k) { return translation(double(k), 0, 0); });
  const Trajectory turned = trajectory_of(5, [&](std::size_t k) { return reference.poses[k] * rotation_z(beta); });
  // E = P^-1 Q = Rz(-beta): no translation error, the whole error is rotation.
  EXPECT_NEAR(absolute_pose_error(reference, turned).statistics.max, 0.0, 1e-12);
  EXPECT_NEAR(absolute_pose_error(reference, turned, PoseRelation::kAngleDeg).statistics.mean, beta * 180.0 / M_PI, 1e-10);
  EXPECT_NEAR(absolute_pose_error(reference, turned, PoseRelation::kAngleRad).statistics.mean, beta, 1e-12);
  const double rot_part = std::sqrt(4.0 - 4.0 * std::cos(beta));
  EXPECT_NEAR(absolute_pose_error(reference, turned, PoseRelation::kRotationPart).statistics.mean, rot_part, 1e-12);
  EXPECT_NEAR(absolute_pose_error(reference, turned, PoseRelation::kFull).statistics.mean, rot_part, 1e-12);

  const Trajectory shifted = trajectory_of(5, [](std::size_t k) { return translation(double(k), 0.5, 0); });
  const MetricResult full = absolute_pose_error(reference, shifted, PoseRelation::kFull);
  EXPECT_NEAR(full.statistics.rmse, 0.5, 1e-12);
  EXPECT_EQ(full.pairs.front(), (IndexPair{0, 0}));
}

TEST(PoseError, MismatchedOrTooShortTrajectoriesAreErrors) {
  const Trajectory one = trajectory_of(1, [](std::size_t) { return translation(0, 0, 0); });
  EXPECT_THROW(relative_pose_error(kReference, one), InputError);
  EXPECT_THROW(relative_pose_error(one, one), InputError);
  EXPECT_THROW(absolute_pose_error(kReference, one), InputError);
  EXPECT_THROW(absolute_pose_error(Trajectory{}, Trajectory{}), InputError);
}

}  // namespace
}  // namespace canyon::eval
