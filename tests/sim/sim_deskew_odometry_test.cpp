// Deskew in the odometry on a 10 Hz HDL-32E drive with motion distortion and traffic (canyon preset, seed 4:
// about 2 m/s at first, then accelerating). Undistorted to the scan's stamp, a sweep registered with a slightly
// wrong motion is off by half the error, and against a local map of keyframes that error fed the next frame's
// motion and grew into an oscillation: frames 0.3-0.64 m off within 30 frames. Undistorted to the middle of
// the sweep (core/odometry/deskew.hpp: sweep_middle) the error's mean vanishes and the track holds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

constexpr std::size_t kFrames = 30;

std::vector<Frame> distorted_drive() {
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = kFrames;
  options.seed = 4;
  Simulation sim(options);
  std::vector<Frame> out;
  for (std::size_t k = 0; k < kFrames; ++k) out.push_back(sim.simulate_frame(k));
  return out;
}

// The first frames carry up to 5 cm of the traffic's pull, deskewed or not (11% of the points move there, and
// robust kernels take off a few millimetres): the first two are held to a start-up bound, the rest to the
// running one.
constexpr std::size_t kStartUp = 3;

struct Errors {
  double startup_m = 0.0, worst_m = 0.0, worst_deg = 0.0, mean_m = 0.0;
};

Errors frame_errors(const std::vector<Frame>& frames, const std::string& method, bool scan_to_model) {
  cpu::CpuBackend backend(0);
  OdometryParams params;
  params.method = method;
  params.deskew = true;
  params.scan_to_model = scan_to_model;
  Odometry odometry(backend, params);
  Errors e;
  for (const Frame& f : frames) odometry.add_frame(f.cloud, f.record.stamp);
  const Trajectory& t = odometry.trajectory();
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const Eigen::Isometry3d truth = frames[k - 1].record.pose.inverse() * frames[k].record.pose;
    const Eigen::Isometry3d d = truth.inverse() * (t.poses[k - 1].inverse() * t.poses[k]);
    double& worst = k < kStartUp ? e.startup_m : e.worst_m;
    worst = std::max(worst, d.translation().norm());
    e.worst_deg = std::max(e.worst_deg, Eigen::AngleAxisd(d.rotation()).angle() * 180.0 / M_PI);
    e.mean_m += d.translation().norm() / double(frames.size() - 1);
  }
  std::printf("%s, %s, deskew: frame-to-frame error frames 1-2 %.4f m, then worst %.4f m; %.3f deg, mean %.4f m\n",
              method.c_str(), scan_to_model ? "scan-to-model" : "scan-to-scan", e.startup_m, e.worst_m, e.worst_deg,
              e.mean_m);
  return e;
}

TEST(DeskewOdometry, AMapOfDeskewedKeyframesHoldsOnADistortedDrive) {
  const std::vector<Frame> frames = distorted_drive();
  for (const std::string method : {"gicp", "vgicp"}) {
    const Errors model = frame_errors(frames, method, true);
    EXPECT_LT(model.startup_m, 0.08) << method;
    EXPECT_LT(model.worst_m, 0.03) << method;
    EXPECT_LT(model.worst_deg, 0.4) << method;
    EXPECT_LT(model.mean_m, 0.012) << method;
    const Errors scan = frame_errors(frames, method, false);
    EXPECT_LT(scan.startup_m, 0.08) << method;
    EXPECT_LT(scan.worst_m, 0.06) << method;
    EXPECT_LT(scan.worst_deg, 0.4) << method;
    EXPECT_LT(model.mean_m, scan.mean_m) << method << ": the map of keyframes drifts less";
  }
}

}  // namespace
}  // namespace canyon::sim
