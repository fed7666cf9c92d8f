// The statistics the report draws and tabulates: Tukey boxes as numpy and the paper compute them, and the
// per-frame factors as the report pairs them with the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"
#include "tests/support/test_data.hpp"
#include "tools/bench/box_stats.hpp"
#include "tools/bench/frame_factors.hpp"

namespace canyon::bench {
namespace {

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Eigen::Isometry3d rotation(double angle, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return T;
}

TEST(BoxStats, QuartilesFenceAndOutliersMatchNumpy) {
  const std::vector<double> sample{0.12, 0.35, 0.2, 0.9, 0.33, 0.41, 0.27, 1.8, 0.3, 0.25};
  const BoxStats b = box_stats(sample);
  EXPECT_NEAR(b.q1, 0.255, 1e-12);
  EXPECT_NEAR(b.q3, 0.395, 1e-12);
  EXPECT_NEAR(b.threshold, 0.605, 1e-12);
  EXPECT_NEAR(b.median, 0.315, 1e-12);
  EXPECT_EQ(b.outliers, 2u);
  EXPECT_EQ(b.fliers, (std::vector<double>{0.9, 1.8}));
  // Whiskers reach the furthest samples inside the fences: 0.41 above, and below (fence 0.045) the minimum.
  EXPECT_DOUBLE_EQ(b.whisker_high, 0.41);
  EXPECT_DOUBLE_EQ(b.whisker_low, 0.12);
  EXPECT_THROW(box_stats({}), InputError);
}

TEST(BoxStats, LowSamplesBeyondTheFenceAreFliersButNotOutliers) {
  const BoxStats b = box_stats({-5.0, 1.0, 1.1, 1.2, 1.3, 1.4});
  EXPECT_EQ(b.outliers, 0u);
  EXPECT_EQ(b.fliers, (std::vector<double>{-5.0}));
  EXPECT_DOUBLE_EQ(b.whisker_low, 1.0);
}

// Frame k's factors belong to the pair (k, k+1): a translation, a rotation and a screw in turn give the
// closed forms |t|, the angle, and sqrt(theta^2 + |rho|^2).
TEST(FrameFactors, MotionDifferenceOfKnownMotionsPerPair) {
  const double theta = 0.9, a = 1.5, h = 0.4;
  Eigen::Isometry3d screw = rotation(theta, Eigen::Vector3d::UnitZ());
  screw.translation() = Eigen::Vector3d(a * std::sin(theta) / theta, a * (1.0 - std::cos(theta)) / theta, h);
  const Eigen::Isometry3d steps[] = {translation(0.3, -1.2, 0.4), rotation(0.8, Eigen::Vector3d(1, -2, 2)), screw};
  Trajectory reference;
  reference.push_back(0.0, Eigen::Isometry3d::Identity());
  for (const auto& step : steps) reference.push_back(reference.size() * 0.1, reference.poses.back() * step);

  const Sequence no_side_files;
  const FrameFactors f = frame_factors(no_side_files, reference, reference.size());
  ASSERT_EQ(f.motion_difference.size(), 3u);
  EXPECT_NEAR(f.motion_difference[0], 1.3, 1e-12);
  EXPECT_NEAR(f.motion_difference[1], 0.8, 1e-12);
  EXPECT_NEAR(f.motion_difference[2], std::sqrt(theta * theta + a * a + h * h), 1e-12);
  EXPECT_TRUE(f.moving_share.empty());
  EXPECT_TRUE(f.source.empty());
  // Fewer frames evaluated: fewer pairs.
  EXPECT_EQ(frame_factors(no_side_files, reference, 2).motion_difference.size(), 1u);
}

TEST(FrameFactors, MovingShareAndMaskElevationComeFromFactorsCsvRowK) {
  const auto dir = test::temp_dir("bench_factors");
  {
    std::ofstream csv(dir / "factors.csv");
    csv << "frame,stamp,motion_difference,moving_share,mask_elevation_deg\n"
           "0,0.0,0.5,0.125,10.5\n1,0.1,0.5,0.25,20.5\n2,0.2,0.5,0.375,30.5\n";
  }
  Sequence sequence;
  sequence.factors_csv = dir / "factors.csv";
  Trajectory reference;
  for (int k = 0; k < 3; ++k) reference.push_back(0.1 * k, translation(0.5 * k, 0, 0));
  const FrameFactors f = frame_factors(sequence, reference, 3);
  EXPECT_EQ(f.source, "factors.csv");
  EXPECT_EQ(f.moving_share, (std::vector<double>{0.125, 0.25}));
  EXPECT_EQ(f.mask_elevation_deg, (std::vector<double>{10.5, 20.5}));

  std::ofstream(dir / "bad.csv") << "frame,stamp,motion_difference,moving_share\n0,0,1,0.5\n";
  EXPECT_THROW(read_factors_csv(dir / "bad.csv"), InputError);
}

TEST(FrameFactors, MovingShareFromTheScansMovingFlagsWithoutFactorsCsv) {
  const auto dir = test::temp_dir("bench_moving");
  Sequence sequence;
  for (int k = 0; k < 3; ++k) {
    PointCloud scan;
    for (int i = 0; i < 8; ++i) {
      scan.points.push_back(v3(float(i + 1), 1.0f, 0.0f));
      scan.moving.push_back(i < 2 * k ? 1 : 0);
    }
    sequence.scans.push_back(dir / ("00000" + std::to_string(k) + ".pcd"));
    write_scan(sequence.scans.back(), scan);
  }
  Trajectory reference;
  for (int k = 0; k < 3; ++k) reference.push_back(0.1 * k, translation(k, 0, 0));
  const FrameFactors f = frame_factors(sequence, reference, 3);
  EXPECT_EQ(f.source, "moving flags");
  EXPECT_EQ(f.moving_share, (std::vector<double>{0.0, 0.25}));
  EXPECT_TRUE(f.mask_elevation_deg.empty());
}

}  // namespace
}  // namespace canyon::bench
