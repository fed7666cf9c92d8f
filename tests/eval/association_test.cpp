#include "core/eval/association.hpp"

#include <gtest/gtest.h>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

using Indices = std::vector<std::size_t>;

TEST(Association, EachStampOfTheShorterTrajectoryTakesItsNearestWithinMaxDiff) {
  // Equal lengths: the estimate's stamps are matched. 0.5 is 0.2 s from anything and is dropped.
  const Association a = associate({0.0, 0.1, 0.2, 0.3}, {0.005, 0.104, 0.3, 0.5}, {0.01, 0.0});
  EXPECT_EQ(a.reference_indices, (Indices{0, 1, 3}));
  EXPECT_EQ(a.estimate_indices, (Indices{0, 1, 2}));
}

TEST(Association, ALongerEstimateIsMatchedFromTheReference) {
  const Association a = associate({1.0, 2.0}, {0.0, 0.999, 1.5, 2.004, 3.0}, {0.01, 0.0});
  EXPECT_EQ(a.reference_indices, (Indices{0, 1}));
  EXPECT_EQ(a.estimate_indices, (Indices{1, 3}));
}

TEST(Association, StampsMayShareAPartner) {
  const Association a = associate({0.0, 0.1, 0.5}, {0.099, 0.101}, {0.01, 0.0});
  EXPECT_EQ(a.reference_indices, (Indices{1, 1}));
  EXPECT_EQ(a.estimate_indices, (Indices{0, 1}));
}

TEST(Association, TheOffsetShiftsTheEstimate) {
  const std::vector<double> reference{10.0, 11.0, 12.0};
  const std::vector<double> estimate{15.0, 16.0, 17.0};
  EXPECT_THROW(associate(reference, estimate, {0.01, 0.0}), InputError);
  EXPECT_EQ(associate(reference, estimate, {0.01, -5.0}).size(), 3u);
  EXPECT_EQ(associate(estimate, {10.0, 11.0}, {0.01, 5.0}).reference_indices, (Indices{0, 1}));
}

TEST(Association, TiesGoToTheLowestIndexLikeNumpyArgmin) {
  EXPECT_EQ(associate({0.0, 2.0}, {1.0}, {5.0, 0.0}).reference_indices, (Indices{0}));
  EXPECT_EQ(associate({2.0, 0.0}, {1.0}, {5.0, 0.0}).reference_indices, (Indices{0}));
  EXPECT_EQ(associate({1.0, 1.0, 1.0}, {1.0}, {0.01, 0.0}).reference_indices, (Indices{0}));
  EXPECT_EQ(associate({5.0, 1.0, 3.0}, {2.9}, {0.5, 0.0}).reference_indices, (Indices{2}));  // unsorted stamps
}

TEST(Association, SelectPosesKeepsTheGivenOrder) {
  Trajectory t;
  for (int k = 0; k < 3; ++k) t.push_back(double(k), Eigen::Isometry3d(Eigen::Translation3d(double(k), 0, 0)));
  const Trajectory picked = select_poses(t, {2, 2, 0});
  EXPECT_EQ(picked.stamps, (std::vector<double>{2.0, 2.0, 0.0}));
  EXPECT_DOUBLE_EQ(picked.poses[2].translation().x(), 0.0);
}

}  // namespace
}  // namespace canyon::eval
