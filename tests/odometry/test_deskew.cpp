// Deskewing with broken per-point times: a NaN, an infinity or 1e300 in one point's time leaves that point
// as measured and every other point deskewed exactly as without it (it once turned the whole sweep to NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/odometry/deskew.hpp"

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

}  // namespace
}  // namespace canyon
