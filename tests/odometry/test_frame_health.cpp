// The per-frame verdict's rules on constructed results: the first frame, a solver that did not converge, too
// few matched points (point-wise methods only), and a translation that H does not constrain.
#include <gtest/gtest.h>

#include "core/odometry/frame_health.hpp"

namespace canyon {
namespace {

FrameResult registered_frame() {
  FrameResult f;
  f.points = 1000;
  f.registration.converged = true;
  f.registration.iterations = 5;
  f.registration.stop = "converged";
  f.registration.inliers = 950;
  f.registration.H = Matrix6d::Identity() * 100.0;
  return f;
}

TEST(FrameHealth, TheFirstFrameIsOk) {
  const FrameHealth h = assess_frame(FrameResult{}, true, HealthParams{});
  EXPECT_EQ(h.verdict, FrameVerdict::kOk);
  EXPECT_EQ(h.reason, "first frame");
}

TEST(FrameHealth, AWellConstrainedConvergedFrameIsOk) {
  const FrameHealth h = assess_frame(registered_frame(), true, HealthParams{});
  EXPECT_EQ(h.verdict, FrameVerdict::kOk);
  EXPECT_TRUE(h.reason.empty());
  EXPECT_STREQ(verdict_name(h.verdict), "ok");
}

TEST(FrameHealth, ASolverThatDidNotConvergeFails) {
  FrameResult f = registered_frame();
  f.registration.converged = false;
  f.registration.stop = "iteration cap";
  const FrameHealth h = assess_frame(f, true, HealthParams{});
  EXPECT_EQ(h.verdict, FrameVerdict::kFailed);
  EXPECT_EQ(h.reason, "not converged (iteration cap)");
}

TEST(FrameHealth, TooFewMatchedPointsFailAPointWiseMethodOnly) {
  FrameResult f = registered_frame();
  f.registration.inliers = 420;
  const FrameHealth h = assess_frame(f, true, HealthParams{});
  EXPECT_EQ(h.verdict, FrameVerdict::kFailed);
  EXPECT_EQ(h.reason, "42% of the points matched, fewer than 50%");
  // A feature-wise method's inliers are feature correspondences, not scan points.
  EXPECT_EQ(assess_frame(f, false, HealthParams{}).verdict, FrameVerdict::kOk);
  HealthParams lenient;
  lenient.min_inlier_ratio = 0.4;
  EXPECT_EQ(assess_frame(f, true, lenient).verdict, FrameVerdict::kOk);
}

TEST(FrameHealth, AShareFarBelowTheRecentFramesFails) {
  FrameResult f = registered_frame();
  f.registration.inliers = 550;  // passes the absolute 50%
  EXPECT_EQ(assess_frame(f, true, HealthParams{}).verdict, FrameVerdict::kOk);
  EXPECT_EQ(assess_frame(f, true, HealthParams{}, 0.65).verdict, FrameVerdict::kOk);
  const FrameHealth h = assess_frame(f, true, HealthParams{}, 0.9);
  EXPECT_EQ(h.verdict, FrameVerdict::kFailed);
  EXPECT_EQ(h.reason, "55% of the points matched, under 80% of the recent frames' 90%");
}

TEST(FrameHealth, AnUnconstrainedTranslationIsDegenerateWhateverTheScale) {
  for (const double scale : {1e-3, 1.0, 1e6}) {
    FrameResult f = registered_frame();
    f.registration.H = Matrix6d::Identity() * scale;
    f.registration.H(3, 3) = 1e-3 * scale;  // x barely constrained: a corridor along x
    const FrameHealth h = assess_frame(f, true, HealthParams{});
    EXPECT_EQ(h.verdict, FrameVerdict::kDegenerate) << "scale " << scale;
    EXPECT_NE(h.reason.find("eigenvalue ratio 0.001 < 0.02"), std::string::npos) << h.reason;
  }
  // Rotation entries do not count: the translation block alone decides.
  FrameResult f = registered_frame();
  f.registration.H(0, 0) = 1e-6;
  EXPECT_EQ(assess_frame(f, true, HealthParams{}).verdict, FrameVerdict::kOk);
}

}  // namespace
}  // namespace canyon
