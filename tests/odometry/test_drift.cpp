// On a generated drive with exact ground truth, registering to a local map of keyframes drifts less than
// registering each scan to the previous one.
#include <gtest/gtest.h>

#include "core/odometry/accuracy.hpp"
#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

struct Drive {
  std::vector<PointCloud> scans;
  Trajectory truth;
};

Drive make_drive(int frames) {
  const test::SyntheticScene scene = test::make_street_scene(5, 260.0);
  Drive d;
  double x = -60.0;
  for (int i = 0; i < frames; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double yaw = 0.03 * std::sin(0.3 * i);
    T.translation() = Eigen::Vector3d(x, 1.0 * std::sin(0.1 * i), 1.8);
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    x += 0.9;
    test::SweepParams sweep;
    sweep.range_noise = 0.03;
    sweep.seed = 1000 + i;
    d.scans.push_back(test::scan_scene(scene, T, sweep));
    d.truth.push_back(0.1 * i, T);
  }
  // The ground truth as odometry reports it: the first pose at the identity.
  const Eigen::Isometry3d first_inv = d.truth.poses[0].inverse();
  for (auto& p : d.truth.poses) p = first_inv * p;
  return d;
}

double final_drift(const Drive& d, bool scan_to_model, AccuracyReport& report) {
  cpu::CpuBackend backend(0);
  OdometryParams params;
  params.method = "gicp";
  params.scan_to_model = scan_to_model;
  Odometry odometry(backend, params);
  for (std::size_t i = 0; i < d.scans.size(); ++i) odometry.add_frame(d.scans[i], d.truth.stamps[i]);
  report = evaluate_accuracy(d.truth, odometry.trajectory());
  return (d.truth.poses.back().translation() - odometry.trajectory().poses.back().translation()).norm();
}

TEST(Drift, ScanToModelDriftsLessThanScanToScan) {
  const Drive d = make_drive(60);
  AccuracyReport s2s, s2m;
  const double drift_s2s = final_drift(d, false, s2s);
  const double drift_s2m = final_drift(d, true, s2m);
  std::printf("scan-to-scan:  final drift %.3f m, APE rmse %.3f m, RPE %.4f m\n", drift_s2s,
              s2s.ape_translation.rmse, s2s.rpe_translation.rmse);
  std::printf("scan-to-model: final drift %.3f m, APE rmse %.3f m, RPE %.4f m\n", drift_s2m,
              s2m.ape_translation.rmse, s2m.rpe_translation.rmse);
  EXPECT_LT(s2m.ape_translation.rmse, s2s.ape_translation.rmse);
  EXPECT_LT(drift_s2m, drift_s2s);
}

}  // namespace
}  // namespace canyon
