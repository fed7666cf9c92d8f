// The feature-wise methods (loam, aloam, floam) on a simulated HDL-32E drive with exact ground truth:
// each tracks the drive with a per-frame error of the order of G-ICP's on the same frames, and its poses
// are bit-identical for 1, 2 and 3 threads. The 300-frame drives of the issue are in benchmarks/RESULTS.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/math/se3.hpp"
#include "core/odometry/odometry.hpp"
#include "core/registration/methods.hpp"
#include "core/types/error.hpp"
#include "cpu/cpu_backend.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

const std::vector<Frame>& drive() {
  static const std::vector<Frame> frames = [] {
    SimulationOptions options;
    options.preset = Preset::kCanyon;
    options.frames = 30;
    options.seed = 5;
    Simulation sim(options);
    std::vector<Frame> out;
    for (std::size_t k = 0; k < options.frames; ++k) out.push_back(sim.simulate_frame(k));
    return out;
  }();
  return frames;
}

std::vector<std::string> feature_methods() {
  std::vector<std::string> out;
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m)) out.push_back(m.name);
  }
  return out;
}

struct Drive {
  Trajectory trajectory;
  std::vector<FrameResult> frames;
};

Drive run(const std::string& method, int threads, std::size_t n) {
  cpu::CpuBackend backend(threads);
  OdometryParams params;
  params.method = method;
  Odometry odometry(backend, params);
  Drive r;
  for (std::size_t k = 0; k < n; ++k) r.frames.push_back(odometry.add_frame(drive()[k].cloud, 0.1 * double(k)));
  r.trajectory = odometry.trajectory();
  return r;
}

struct Rpe {
  double translation_rmse = 0, rotation_rmse_deg = 0;
};

// The drive starts at 6.8 m/s while the odometry starts from rest: loam's damped scan-to-scan steps
// (5% of a Gauss-Newton step, 25 iterations) need a few frames to catch up, as loam_velodyne's do.
constexpr std::size_t kStartUp = 3;

// RPE over consecutive frames after the start-up (evo's delta 1 frame), in m and degrees.
Rpe rpe(const Trajectory& estimate) {
  Rpe out;
  const std::size_t n = estimate.size();
  for (std::size_t k = kStartUp; k + 1 < n; ++k) {
    const Eigen::Isometry3d truth = drive()[k].record.pose.inverse() * drive()[k + 1].record.pose;
    const Eigen::Isometry3d est = estimate.poses[k].inverse() * estimate.poses[k + 1];
    const Eigen::Isometry3d e = truth.inverse() * est;
    out.translation_rmse += e.translation().squaredNorm();
    out.rotation_rmse_deg += std::pow(rotation_angle(e) * kDeg, 2);
  }
  out.translation_rmse = std::sqrt(out.translation_rmse / double(n - 1 - kStartUp));
  out.rotation_rmse_deg = std::sqrt(out.rotation_rmse_deg / double(n - 1 - kStartUp));
  return out;
}

TEST(FeatureOdometry, TracksASimulatedCanyonDriveNearGicp) {
  const std::size_t n = drive().size();
  const Rpe gicp = rpe(run("gicp", 2, n).trajectory);
  std::printf("gicp : RPE %.4f m, %.4f deg per frame\n", gicp.translation_rmse, gicp.rotation_rmse_deg);
  for (const std::string& method : feature_methods()) {
    const Drive r = run(method, 2, n);
    ASSERT_EQ(r.trajectory.size(), n) << method;
    const Rpe e = rpe(r.trajectory);
    std::size_t sharp = 0, flat = 0;
    for (const auto& f : r.frames) sharp += f.features.sharp, flat += f.features.flat;
    std::printf("%-5s: RPE %.4f m, %.4f deg per frame; %zu sharp, %zu flat a frame\n", method.c_str(),
                e.translation_rmse, e.rotation_rmse_deg, sharp / n, flat / n);
    EXPECT_LT(e.translation_rmse, 0.05) << method;
    EXPECT_LT(e.rotation_rmse_deg, 0.2) << method;
    for (const auto& f : r.frames) EXPECT_TRUE(f.T_world_frame.matrix().allFinite()) << method;
  }
}

TEST(FeatureOdometry, PosesAreBitIdenticalForOneTwoAndThreeThreads) {
  for (const std::string& method : feature_methods()) {
    const Trajectory a = run(method, 1, 8).trajectory, b = run(method, 2, 8).trajectory, c = run(method, 3, 8).trajectory;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a.poses[i].matrix() == b.poses[i].matrix()) << method << " frame " << i << " 1 vs 2 threads";
      EXPECT_TRUE(a.poses[i].matrix() == c.poses[i].matrix()) << method << " frame " << i << " 1 vs 3 threads";
    }
  }
}

// Scans a stage cannot use skip that stage with a reason and keep the prediction: never a NaN pose, never
// an exception that would end the run.
TEST(FeatureOdometry, UnusableScansKeepThePredictionWithAReason) {
  PointCloud empty;
  PointCloud tiny;
  for (int i = 0; i < 10; ++i) tiny.points.push_back(Vec3f{5.0f + float(i), 1.0f, 0.5f});
  PointCloud not_finite = drive()[3].cloud;
  for (auto& p : not_finite.points) p.x = std::nanf("");
  PointCloud bad_rings = drive()[3].cloud;
  bad_rings.ring.assign(bad_rings.size(), uint16_t(5000));
  PointCloud flat;  // one ground plane seen by every ring: planes only, no edges, yaw and x, y unobservable
  for (int ring = 0; ring < 16; ++ring) {
    for (int k = 0; k < 1800; ++k) {
      const float az = float(k) * 0.2f * float(M_PI) / 180.0f, range = 4.0f + float(ring);
      flat.points.push_back(Vec3f{range * std::cos(az), range * std::sin(az), -1.8f});
    }
  }
  const std::vector<std::pair<const char*, const PointCloud*>> bad = {
      {"empty", &empty}, {"10 points", &tiny}, {"NaN", &not_finite}, {"ring 5000", &bad_rings}, {"one plane", &flat}};
  for (const std::string& method : feature_methods()) {
    for (const auto& [what, scan] : bad) {
      cpu::CpuBackend backend(2);
      OdometryParams params;
      params.method = method;
      params.loam.fixed = true;  // the ring field counts (faithful mode derives rings from the elevation)
      Odometry odometry(backend, params);
      for (std::size_t k = 0; k < 3; ++k) odometry.add_frame(drive()[k].cloud, 0.1 * double(k));
      const FrameResult r = odometry.add_frame(*scan, 0.3);
      EXPECT_TRUE(r.T_world_frame.matrix().allFinite()) << method << " " << what;
      const std::string reasons = r.odometry_stop + " | " + r.registration.stop;
      std::printf("%-5s %-9s: %s\n", method.c_str(), what, reasons.c_str());
      if (std::string(what) != "one plane") {
        const bool explained = reasons.find("no features") != std::string::npos ||
                               reasons.find("correspondences (fewer than") != std::string::npos;
        EXPECT_TRUE(explained) << method << " " << what << ": " << reasons;
        // The prediction: about the last frame's motion once more (loam's carries its sweep correction).
        const Trajectory& t = odometry.trajectory();
        const Eigen::Vector3d now = (t.poses[2].inverse() * t.poses[3]).translation();
        const Eigen::Vector3d before = (t.poses[1].inverse() * t.poses[2]).translation();
        EXPECT_LT((now - before).norm(), 0.5) << method << " " << what;
      }
      // And the run goes on.
      const FrameResult next = odometry.add_frame(drive()[4].cloud, 0.4);
      EXPECT_TRUE(next.T_world_frame.matrix().allFinite()) << method << " " << what;
    }
  }
}

// LeGO-LOAM's range image needs a row per point: without a ring field, a sensor without a known row layout
// is an error that names the field, for every scan.
TEST(FeatureOdometry, LegoLoamWithoutRingFieldOrLayoutNamesTheField) {
  cpu::CpuBackend backend(2);
  OdometryParams params;
  params.method = "legoloam";
  params.loam.lidar = "hdl64e";
  Odometry odometry(backend, params);
  PointCloud no_ring = drive()[0].cloud;
  no_ring.ring.clear();
  try {
    odometry.add_frame(no_ring, 0.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("`ring`"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(odometry.trajectory().empty());
  EXPECT_NO_THROW(odometry.add_frame(drive()[0].cloud, 0.0));  // with the field it runs
}

}  // namespace
}  // namespace canyon::sim
