// Deskewing: to an instant `at` within the sweep, the middle of a sweep's times, and broken per-point times (a
// NaN, an infinity or 1e300 in one point's time leaves that point as measured and every other point deskewed
// exactly as without it; it once turned the whole sweep to NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/math/se3.hpp"
#include "core/odometry/deskew.hpp"
#include "cpu/cpu_backend.hpp"

namespace canyon {
namespace {

PointCloud sweep(std::size_t n) {
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * double(i) / double(n);
    c.points.push_back(Vec3f{float(10.0 * std::cos(a)), float(10.0 * std::sin(a)), 0.5f});
    c.time.push_back(0.1 * double(i) / double(n));
  }
  return c;
}

TEST(Deskew, BrokenPointTimesLeaveThosePointsAndNothingElse) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = Eigen::Vector3d(1.0, 0.1, 0.0);
  motion.linear() = Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const PointCloud clean = sweep(200);
  const PointCloud reference = deskew(clean, motion, 0.1);

  PointCloud broken = clean;
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e300};
  for (const double t : bad) {
    broken.points.push_back(Vec3f{3.0f, 4.0f, 5.0f});
    broken.time.push_back(t);
  }
  const PointCloud out = deskew(broken, motion, 0.1);
  ASSERT_EQ(out.size(), clean.size() + 3);
  for (std::size_t i = 0; i < clean.size(); ++i) {
    EXPECT_EQ(out.points[i].x, reference.points[i].x) << i;
    EXPECT_EQ(out.points[i].y, reference.points[i].y) << i;
    EXPECT_EQ(out.points[i].z, reference.points[i].z) << i;
  }
  for (std::size_t i = clean.size(); i < out.size(); ++i) {
    EXPECT_EQ(out.points[i].x, 3.0f);
    EXPECT_EQ(out.points[i].y, 4.0f);
    EXPECT_EQ(out.points[i].z, 5.0f);
  }
  // The motion really moved the others: the test compares deskewed points, not untouched ones.
  EXPECT_GT(std::fabs(reference.points[150].x - clean.points[150].x), 0.05f);
}

Eigen::Isometry3d turning_motion() {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = Eigen::Vector3d(1.0, 0.1, 0.0);
  motion.linear() = Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return motion;
}

TEST(Deskew, ToAnInstantOfTheSweepIsToTheStampMovedOnByThatMuchMotion) {
  const Eigen::Isometry3d motion = turning_motion();
  const PointCloud c = sweep(200);
  const double at = c.time[100];
  const PointCloud to_stamp = deskew(c, motion, 0.1), to_middle = deskew(c, motion, 0.1, at);
  const Eigen::Isometry3d stamp_to_at = motion_over(motion, at, 0.1);
  for (std::size_t i = 0; i < c.size(); i += 7) {
    const Eigen::Vector3d expected =
        stamp_to_at.inverse() * Eigen::Vector3d(to_stamp.points[i].x, to_stamp.points[i].y, to_stamp.points[i].z);
    EXPECT_NEAR(to_middle.points[i].x, expected.x(), 1e-4) << i;
    EXPECT_NEAR(to_middle.points[i].y, expected.y(), 1e-4) << i;
    EXPECT_NEAR(to_middle.points[i].z, expected.z(), 1e-4) << i;
  }
  // The point measured at `at` stays where it was measured, up to the 1024 instants deskew evaluates the motion at
  // (0.1 ms apart here, 1 mm at 10 m/s).
  EXPECT_NEAR(to_middle.points[100].x, c.points[100].x, 1e-3);
  EXPECT_NEAR(to_middle.points[100].y, c.points[100].y, 1e-3);
  EXPECT_NEAR((motion_over(motion, 0.1, 0.1).matrix() - motion.matrix()).norm(), 0.0, 1e-12);
  EXPECT_TRUE(motion_over(motion, 0.0, 0.1).isApprox(Eigen::Isometry3d::Identity()));
}

TEST(Deskew, TheSweepsMiddleIsHalfwayThroughItsUsableTimes) {
  PointCloud c = sweep(200);  // times 0 .. 0.0995 s
  EXPECT_NEAR(sweep_middle(c, 0.1), 0.04975, 1e-6);
  c.points.push_back(Vec3f{1.0f, 0.0f, 0.0f});
  c.time.push_back(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NEAR(sweep_middle(c, 0.1), 0.04975, 1e-6);
  for (auto& t : c.time) t -= 0.1f;  // stamped at the sweep's end, as some drivers do
  EXPECT_NEAR(sweep_middle(c, 0.1), 0.04975 - 0.1, 1e-6);
  c.time.clear();
  EXPECT_EQ(sweep_middle(c, 0.1), 0.0);
}

TEST(Deskew, EveryThreadCountGivesTheSamePointsAndMiddle) {
  PointCloud c = sweep(100000);  // cut into blocks of at least 8192 points
  c.time[777] = std::numeric_limits<float>::quiet_NaN();
  c.time[54321] = 1e30f;
  const Eigen::Isometry3d motion = turning_motion();
  const double middle = sweep_middle(c, 0.1);
  const PointCloud one = deskew(c, motion, 0.1, middle);
  for (const int threads : {2, 3, 8}) {
    EXPECT_EQ(sweep_middle(c, 0.1, threads), middle) << threads;
    const PointCloud out = deskew(c, motion, 0.1, middle, threads);
    ASSERT_EQ(out.size(), one.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      differ += out.points[i].x != one.points[i].x || out.points[i].y != one.points[i].y ||
                out.points[i].z != one.points[i].z;
    }
    EXPECT_EQ(differ, 0u) << threads << " threads";
  }
  EXPECT_EQ(one.points[777].x, c.points[777].x);  // the broken times left their points as measured
  EXPECT_GT(std::fabs(one.points[90000].y - c.points[90000].y), 0.01f);
}

// The odometry deskews a sweep where it lives (Backend::deskew): on the CPU backend, every thread count moves each
// point exactly as the host function does, broken times included, and an empty table moves nothing.
TEST(Deskew, TheBackendMovesAnUploadedSweepAsTheHostFunctionDoes) {
  PointCloud c = sweep(50000);
  c.time[7] = std::numeric_limits<float>::quiet_NaN();
  c.time[9] = std::numeric_limits<float>::infinity();
  const Eigen::Isometry3d motion = turning_motion();
  const double middle = sweep_middle(c, 0.1);
  const PointCloud reference = deskew(c, motion, 0.1, middle);
  for (const int threads : {1, 2, 3}) {
    cpu::CpuBackend backend(threads);
    const DeskewTable table = deskew_table(c, motion, 0.1, middle, threads);
    ASSERT_EQ(table.poses.size(), std::size_t(kDeskewSteps + 1));
    const PointCloud out = backend.download(*backend.deskew(*backend.upload_sweep(c), table));
    ASSERT_EQ(out.size(), c.size());
    std::size_t different = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      different += std::memcmp(&out.points[i], &reference.points[i], sizeof(Vec3f)) != 0 ? 1 : 0;
    }
    EXPECT_EQ(different, 0u) << threads;
    EXPECT_EQ(out.points[7].x, c.points[7].x);
    const PointCloud unmoved = backend.download(*backend.deskew(*backend.upload_sweep(c), DeskewTable{}));
    EXPECT_EQ(std::memcmp(unmoved.points.data(), c.points.data(), c.size() * sizeof(Vec3f)), 0);
  }
  PointCloud timeless = c;
  timeless.time.clear();
  EXPECT_TRUE(deskew_table(timeless, motion, 0.1).poses.empty());
  timeless.time.assign(c.size(), std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(deskew_table(timeless, motion, 0.1).poses.empty());  // no usable time at all
}

// A downsampled sweep keeps each voxel's mean point time (summed in double in point order), which is what
// deskewing it again reads.
TEST(Deskew, ADownsampledSweepKeepsEachVoxelsMeanTime) {
  PointCloud c;
  // Three voxels of a 1 m grid, the middle one hit at two instants far apart (the seam of a sweep).
  const float xs[] = {0.2f, 0.7f, 1.5f, 1.6f, 1.4f, 2.5f};
  const float ts[] = {0.01f, 0.02f, 0.001f, 0.099f, 0.05f, 0.03f};
  for (int i = 0; i < 6; ++i) {
    c.points.push_back(Vec3f{xs[i] + 5.0f, 0.5f, 0.5f});
    c.time.push_back(ts[i]);
  }
  cpu::CpuBackend backend(2);
  const PointCloud down = backend.download(*backend.downsample(*backend.upload_sweep(c), {1.0f, 0.0f, 1e9f}));
  ASSERT_EQ(down.size(), 3u);
  ASSERT_EQ(down.time.size(), 3u);
  EXPECT_EQ(down.time[0], float((double(ts[0]) + double(ts[1])) / 2.0));
  EXPECT_EQ(down.time[1], float((double(ts[2]) + double(ts[3]) + double(ts[4])) / 3.0));
  EXPECT_EQ(down.time[2], ts[5]);
  // Without a leaf every point in range is kept with its own time.
  const PointCloud all = backend.download(*backend.downsample(*backend.upload_sweep(c), {0.0f, 0.0f, 1e9f}));
  ASSERT_EQ(all.time.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(all.time[i], ts[i]);
  // A cloud uploaded without times gets none.
  EXPECT_FALSE(backend.download(*backend.downsample(*backend.upload(c), {1.0f, 0.0f, 1e9f})).has_time());
}

// A target is undistorted again with its own motion once that is estimated: redeskew_table takes points
// deskewed with the predicted motion to where the new one puts them, as if the sweep had been deskewed with it
// in the first place, and turns each covariance with its point.
TEST(Deskew, DeskewingAgainWithANewerMotionIsDeskewingWithItFromTheStart) {
  const PointCloud c = sweep(20000);
  const Eigen::Isometry3d predicted = turning_motion();
  Vector6d xi;
  xi << 0.002, -0.001, 0.09, 1.1, 0.14, 0.01;  // the motion estimated after registration
  const Eigen::Isometry3d estimated = se3_exp(xi);
  const double middle = sweep_middle(c, 0.1);
  const DeskewWindow window = *deskew_window(c, 0.1);
  cpu::CpuBackend backend(2);
  // Downsampling without a leaf keeps every point with its own time, so the comparison is point by point.
  const DeskewTable predicted_table = deskew_table(window, predicted, 0.1, middle);
  auto first = backend.downsample(*backend.deskew(*backend.upload_sweep(c), predicted_table), {0.0f, 0.0f, 1e9f});
  backend.estimate_covariances(*first, {10, CovarianceRegularization::kPlane});
  const PointCloud before = backend.download(*first);
  const PointCloud again =
      backend.download(*backend.deskew(*first, redeskew_table(window, predicted, 0.1, estimated, 0.1, middle)));
  const PointCloud direct = deskew(c, estimated, 0.1, middle);
  ASSERT_EQ(again.size(), c.size());
  ASSERT_TRUE(again.has_covariances());
  ASSERT_TRUE(again.has_time());
  double worst = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    worst = std::max(worst, std::sqrt(double(squared_norm(again.points[i] - direct.points[i]))));
    moved = std::max(moved, std::sqrt(double(squared_norm(again.points[i] - before.points[i]))));
    const Sym3f& a = again.covariances[i];
    const Sym3f& b = before.covariances[i];
    // A rotation keeps the trace.
    EXPECT_NEAR(a.xx + a.yy + a.zz, b.xx + b.yy + b.zz, 1e-5 * (b.xx + b.yy + b.zz)) << i;
  }
  std::printf("deskewed again: %.2g m from the direct deskew at most, points moved up to %.3f m\n", worst, moved);
  EXPECT_LT(worst, 2e-5);  // float rounding of two composed poses on points 10 m away
  EXPECT_GT(moved, 0.02);  // and the two motions really put the points apart
}

}  // namespace
}  // namespace canyon
