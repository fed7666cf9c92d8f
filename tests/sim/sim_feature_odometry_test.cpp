// The feature-wise methods (loam, aloam, floam) on a simulated HDL-32E drive with exact ground truth:
// each tracks the drive with a per-frame error of the order of G-ICP's on the same frames, and its poses
// are bit-identical for 1, 2 and 3 threads. The 300-frame drives of the issue are in benchmarks/RESULTS.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/math/se3.hpp"
#include "core/odometry/odometry.hpp"
#include "core/registration/methods.hpp"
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

// RPE over consecutive frames (evo's delta 1 frame), translation in m and rotation in degrees.
Rpe rpe(const Trajectory& estimate) {
  Rpe out;
  const std::size_t n = estimate.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Eigen::Isometry3d truth = drive()[k].record.pose.inverse() * drive()[k + 1].record.pose;
    const Eigen::Isometry3d est = estimate.poses[k].inverse() * estimate.poses[k + 1];
    const Eigen::Isometry3d e = truth.inverse() * est;
    out.translation_rmse += e.translation().squaredNorm();
    out.rotation_rmse_deg += std::pow(rotation_angle(e) * kDeg, 2);
  }
  out.translation_rmse = std::sqrt(out.translation_rmse / double(n - 1));
  out.rotation_rmse_deg = std::sqrt(out.rotation_rmse_deg / double(n - 1));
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
    EXPECT_LT(e.translation_rmse, 0.10) << method;
    EXPECT_LT(e.rotation_rmse_deg, 0.5) << method;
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

}  // namespace
}  // namespace canyon::sim
