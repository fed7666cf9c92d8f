#include "core/eval/pose_pairs.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/types/error.hpp"
#include "tests/eval/trajectory_builders.hpp"

namespace canyon::eval {
namespace {

using test::rotation_z;
using test::trajectory_of;
using test::translation;

PairOptions by(double delta, DeltaUnit unit, bool all_pairs = false) {
  PairOptions o;
  o.delta = delta;
  o.unit = unit;
  o.all_pairs = all_pairs;
  return o;
}

const Trajectory kLine = trajectory_of(10, [](std::size_t k) { return translation(double(k), 0, 0); });

TEST(PosePairs, FrameDeltasAboveOneDoNotOverlapUnlessAllPairs) {
  EXPECT_EQ(select_pose_pairs(kLine, by(3, DeltaUnit::kFrames)), (IndexPairs{{0, 3}, {3, 6}, {6, 9}}));
  EXPECT_EQ(select_pose_pairs(kLine, by(4, DeltaUnit::kFrames)), (IndexPairs{{0, 4}, {4, 8}}));
  EXPECT_EQ(select_pose_pairs(kLine, by(3, DeltaUnit::kFrames, true)),
            (IndexPairs{{0, 3}, {1, 4}, {2, 5}, {3, 6}, {4, 7}, {5, 8}, {6, 9}}));
}

TEST(PosePairs, MetersAccumulatePathLengthAndSkipTheFirstPose) {
  // Sums 1, 2, 3 >= 2.5 records pose 3, then the sum restarts.
  EXPECT_EQ(select_pose_pairs(kLine, by(2.5, DeltaUnit::kMeters)), (IndexPairs{{3, 6}, {6, 9}}));
}

TEST(PosePairs, MetersAllPairsTakeTheClosestPathLengthWithinTolerance) {
  // Path lengths 0, 1, 3, 3 (standing still), 4.5.
  const double x[] = {0, 1, 3, 3, 4.5};
  const Trajectory t = trajectory_of(5, [&](std::size_t k) { return translation(x[k], 0, 0); });
  // From pose 0, poses 2 and 3 are both 3 m away: the first one counts. Nothing else is within 0.3 m of 3 m.
  EXPECT_EQ(select_pose_pairs(t, by(3, DeltaUnit::kMeters, true)), (IndexPairs{{0, 2}}));
  PairOptions loose = by(3, DeltaUnit::kMeters, true);
  loose.rel_delta_tol = 0.2;  // 0.6 m: 1 -> 4.5 (3.5 m) now qualifies
  EXPECT_EQ(select_pose_pairs(t, loose), (IndexPairs{{0, 2}, {1, 4}}));
}

TEST(PosePairs, PairsFollowTheTrajectoryTheyAreBuiltFrom) {
  const Trajectory twice = trajectory_of(10, [](std::size_t k) { return translation(2.0 * double(k), 0, 0); });
  EXPECT_EQ(select_pose_pairs(twice, by(3, DeltaUnit::kMeters)), (IndexPairs{{2, 4}, {4, 6}, {6, 8}}));
  EXPECT_EQ(select_pose_pairs(kLine, by(3, DeltaUnit::kMeters)), (IndexPairs{{3, 6}, {6, 9}}));
}

const double kTenDegrees = 10.0 * M_PI / 180.0;
const Trajectory kTurning = trajectory_of(10, [](std::size_t k) { return rotation_z(double(k) * kTenDegrees); });

TEST(PosePairs, DegreesAndRadiansAccumulateTheRotationOfEachStep) {
  // 10, 20, 30 degrees >= 25: a pair closes every third step.
  const IndexPairs expected{{0, 3}, {3, 6}, {6, 9}};
  EXPECT_EQ(select_pose_pairs(kTurning, by(25, DeltaUnit::kDegrees)), expected);
  EXPECT_EQ(select_pose_pairs(kTurning, by(25.0 * M_PI / 180.0, DeltaUnit::kRadians)), expected);
  EXPECT_EQ(select_pose_pairs(kTurning, by(45, DeltaUnit::kDegrees)), (IndexPairs{{0, 5}}));
}

TEST(PosePairs, AngularAllPairsKeepEveryPairWithinTolerance) {
  // Direct relative angles are 10 (j - i) degrees; 30 +- 3 keeps j - i = 3 only.
  EXPECT_EQ(select_pose_pairs(kTurning, by(30, DeltaUnit::kDegrees, true)),
            (IndexPairs{{0, 3}, {1, 4}, {2, 5}, {3, 6}, {4, 7}, {5, 8}, {6, 9}}));
  PairOptions wide = by(35, DeltaUnit::kDegrees, true);
  wide.rel_delta_tol = 0.3;  // 24.5 .. 45.5 degrees: j - i = 3 and 4
  EXPECT_EQ(select_pose_pairs(kTurning, wide).size(), 7u + 6u);
}

TEST(PosePairs, UnusableDeltasAreErrors) {
  EXPECT_THROW(select_pose_pairs(kLine, by(0, DeltaUnit::kFrames)), InputError);
  EXPECT_THROW(select_pose_pairs(kLine, by(-1, DeltaUnit::kMeters)), InputError);
  EXPECT_THROW(select_pose_pairs(kLine, by(1.5, DeltaUnit::kFrames)), InputError);
  EXPECT_THROW(select_pose_pairs(kLine, by(190, DeltaUnit::kDegrees)), InputError);
  EXPECT_THROW(select_pose_pairs(kLine, by(10, DeltaUnit::kFrames)), InputError);  // no pair
  EXPECT_THROW(select_pose_pairs(kLine, by(5, DeltaUnit::kDegrees)), InputError);  // never turns
}

// Frame deltas beyond size_t's range once converted to a step of 0, and the pair walk never ended.
TEST(PosePairs, FrameDeltasBeyondTheTrajectoryAreErrors) {
  for (const double delta : {1e20, 18446744073709551616.0, 11.0, double(NAN), double(INFINITY), -3.0}) {
    for (const bool all_pairs : {false, true}) {
      try {
        select_pose_pairs(kLine, by(delta, DeltaUnit::kFrames, all_pairs));
        ADD_FAILURE() << "delta " << delta << " was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("delta"), std::string::npos) << e.what();
      }
    }
  }
  try {
    select_pose_pairs(kLine, by(1e20, DeltaUnit::kFrames));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("delta 1e+20 frames"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("10 poses"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace canyon::eval
