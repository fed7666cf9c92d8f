#include "core/eval/kitti_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/types/error.hpp"
#include "tests/eval/trajectory_builders.hpp"

namespace canyon::eval {
namespace {

using test::rotation_z;
using test::trajectory_of;
using test::translation;

constexpr std::size_t kFrames = 1001;
constexpr double kLengths[] = {100, 200, 300, 400, 500, 600, 700, 800};

// Ground truth: 1 m per frame along x (10 m/s at KITTI's 10 Hz), so path lengths are whole numbers,
// exact in float, and a segment of length L ends L + 1 frames after its start.
const Trajectory kGroundTruth = trajectory_of(kFrames, [](std::size_t k) { return translation(double(k), 0, 0); });

// Segments start every 10 frames while start + L + 1 is a frame.
std::size_t segments_of_length(double L) { return (kFrames - 2 - std::size_t(L)) / 10 + 1; }

TEST(KittiMetric, AConstantScaleDriftGivesItsPercentage) {
  // The estimate travels 1 % too far: every segment is off by 1 % of its L + 1 metres.
  const Trajectory estimate = trajectory_of(kFrames, [](std::size_t k) { return translation(1.01 * double(k), 0, 0); });
  const KittiResult r = kitti_odometry_error(kGroundTruth, estimate);

  std::size_t total = 0;
  double sum = 0.0;
  for (double L : kLengths) {
    total += segments_of_length(L);
    sum += double(segments_of_length(L)) * 0.01 * (L + 1.0) / L;
  }
  ASSERT_EQ(r.segments.size(), total);  // 90 + 80 + ... + 20 = 440
  EXPECT_EQ(total, 440u);
  for (const KittiSegment& s : r.segments) {
    EXPECT_EQ(s.last_frame, s.first_frame + std::size_t(s.length) + 1);
    EXPECT_NEAR(s.translation_error, 0.01 * (s.length + 1.0) / s.length, 1e-7);
    EXPECT_EQ(s.rotation_error, 0.0f);
    EXPECT_NEAR(s.speed, s.length / (0.1 * (s.length + 2.0)), 1e-5);
  }
  EXPECT_NEAR(r.translation_error, sum / double(total), 1e-7);
  EXPECT_EQ(r.rotation_error, 0.0f);
  EXPECT_NEAR(r.translation_statistics.mean, 100.0 * sum / double(total), 1e-5);

  ASSERT_EQ(r.by_length.size(), 8u);
  for (const KittiBin& bin : r.by_length) {
    EXPECT_EQ(bin.segments, segments_of_length(bin.center));
    EXPECT_NEAR(bin.translation_error, 0.01 * (bin.center + 1.0) / bin.center, 1e-7);
  }
  // Every segment runs at 9.8 .. 9.98 m/s, inside the 8 and 10 m/s speed bins (+-2 m/s).
  ASSERT_EQ(r.by_speed.size(), 2u);
  EXPECT_EQ(r.by_speed[0].center, 8.0f);
  EXPECT_EQ(r.by_speed[1].center, 10.0f);
  EXPECT_EQ(r.by_speed[0].segments, total);
}

TEST(KittiMetric, AConstantHeadingDriftGivesItsRatePerMetre) {
  const double per_frame = 1e-3;  // rad
  const Trajectory estimate = trajectory_of(
      kFrames, [&](std::size_t k) { return translation(double(k), 0, 0) * rotation_z(per_frame * double(k)); });
  const KittiResult r = kitti_odometry_error(kGroundTruth, estimate);
  double sum = 0.0;
  for (const KittiSegment& s : r.segments) {
    const double expected = per_frame * (s.length + 1.0) / s.length;  // (L + 1) frames of drift over L metres
    EXPECT_NEAR(s.rotation_error, expected, 1e-4 * expected);
    sum += expected;
  }
  EXPECT_NEAR(r.rotation_error, sum / double(r.segments.size()), 1e-4 * per_frame);
  // The devkit's mean is summed in float; the statistics of the per-segment values are summed in double.
  const double deg_per_100m = double(r.rotation_error) * 180.0 / M_PI * 100.0;
  EXPECT_NEAR(r.rotation_statistics.mean, deg_per_100m, 1e-5 * deg_per_100m);
}

TEST(KittiMetric, RotationErrorsBelowSinglePrecisionReadAsZero) {
  // 1e-5 rad over a segment: cos(1e-5) = 1 - 5e-11 is 1 in float, so the devkit scores no rotation error.
  const double per_frame = 1e-7;
  const Trajectory estimate = trajectory_of(
      kFrames, [&](std::size_t k) { return translation(double(k), 0, 0) * rotation_z(per_frame * double(k)); });
  const KittiResult r = kitti_odometry_error(kGroundTruth, estimate);
  for (const KittiSegment& s : r.segments) EXPECT_EQ(s.rotation_error, 0.0f);
}

TEST(KittiMetric, SegmentEndsFollowTheSinglePrecisionPathLength) {
  // 0.1 m steps: in float the path passes 200 m at frame 2000, in double only after it.
  const std::size_t n = 2001;
  const Trajectory line = trajectory_of(n, [](std::size_t k) { return translation(0.1 * double(k), 0, 0); });
  double exact = 0.0;
  for (std::size_t k = 1; k < n; ++k) exact += (line.poses[k].translation() - line.poses[k - 1].translation()).norm();
  ASSERT_LE(exact, 200.0);
  const std::vector<KittiSegment> segments = kitti_segments(line, line);
  const auto it = std::find_if(segments.begin(), segments.end(),
                               [](const KittiSegment& s) { return s.first_frame == 0 && s.length == 200.0f; });
  ASSERT_NE(it, segments.end());
  EXPECT_EQ(it->last_frame, n - 1);
}

TEST(KittiMetric, SequencesPoolTheirSegments) {
  const Trajectory estimate = trajectory_of(kFrames, [](std::size_t k) { return translation(1.01 * double(k), 0, 0); });
  std::vector<KittiSegment> pooled = kitti_segments(kGroundTruth, estimate);
  const Trajectory short_gt = trajectory_of(200, [](std::size_t k) { return translation(double(k), 0, 0); });
  const std::vector<KittiSegment> short_segments = kitti_segments(short_gt, short_gt);
  pooled.insert(pooled.end(), short_segments.begin(), short_segments.end());
  const KittiResult r = kitti_summary(pooled);
  EXPECT_EQ(r.segments.size(), 440u + short_segments.size());
  EXPECT_LT(r.translation_error, kitti_odometry_error(kGroundTruth, estimate).translation_error);
}

TEST(KittiMetric, ShortOrMismatchedTrajectoriesAreErrors) {
  const Trajectory short_gt = trajectory_of(50, [](std::size_t k) { return translation(double(k), 0, 0); });
  EXPECT_THROW(kitti_odometry_error(short_gt, short_gt), InputError);
  EXPECT_THROW(kitti_odometry_error(kGroundTruth, short_gt), InputError);
}

}  // namespace
}  // namespace canyon::eval
