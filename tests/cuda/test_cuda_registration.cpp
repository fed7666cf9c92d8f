// Whole registrations on both backends: the final pose after the same fixed number of Gauss-Newton
// iterations, odometry over the real KITTI scans and a simulated drive, and bit-identical repeats.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>

#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/odometry/odometry.hpp"
#include "core/odometry/register_scans.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/cuda/cuda_test_support.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/real_pair.hpp"
#include "tests/support/synthetic_scene.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

// Exactly `iterations` steps: no convergence test, no damping decisions to flip (NDT keeps its line search).
OdometryParams fixed_iterations(const std::string& method, int iterations) {
  OdometryParams p;
  p.method = method;
  p.solver.levenberg_marquardt = false;
  p.solver.max_iterations = iterations;
  p.solver.rotation_epsilon = 0.0;
  p.solver.translation_epsilon = 0.0;
  p.ndt.solver.max_iterations = iterations;
  p.ndt.solver.transformation_epsilon = 1e-12;
  return p;
}

// The registry's methods, point-to-point ICP left out where `with_icp` is false.
std::vector<std::string> methods(bool with_icp) {
  std::vector<std::string> out;
  for (const Method& m : registered_methods()) {
    if ((with_icp || m.factor != FactorKind::kPointToPoint) && runs_on(m, "cuda")) out.push_back(m.name);
  }
  return out;
}

std::pair<PointCloud, PointCloud> registration_pair() {
  if (!test::data_dir().empty() && std::filesystem::exists(test::data_dir() / "fast_gicp_pair")) {
    test::RealPair pair = test::load_real_pair();
    return {std::move(pair.target), std::move(pair.source)};
  }
  std::printf("CANYON_DATA has no fast_gicp_pair: registering two synthetic sweeps\n");
  std::vector<test::NamedScan> scans = test::parity_scans();
  return {std::move(scans[0].cloud), std::move(scans[1].cloud)};
}

TEST(CudaRegistration, FinalPoseMatchesTheCpuAfterTheSameIterations) {
  CANYON_REQUIRE_GPU();
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  const auto [target, source] = registration_pair();
  for (const std::string& method : methods(true)) {
    const OdometryParams params = fixed_iterations(method, 10);
    const RegistrationResult a = register_scans(cpu, target, source, Eigen::Isometry3d::Identity(), params);
    const RegistrationResult b = register_scans(gpu, target, source, Eigen::Isometry3d::Identity(), params);
    const test::PoseError e = test::pose_error(a.T_target_source, b.T_target_source);
    EXPECT_EQ(a.iterations, b.iterations) << method;
    EXPECT_LT(e.translation, 1e-5) << method;
    EXPECT_LT(e.rotation_deg, 1e-4) << method;
    std::printf("%-7s %2d iterations: GPU vs CPU %.3g m, %.3g deg (%zu inliers)\n", method.c_str(), b.iterations,
                e.translation, e.rotation_deg, b.inliers);
  }
}

TEST(CudaRegistration, RepeatedRunsAreBitIdentical) {
  CANYON_REQUIRE_GPU();
  const auto [target, source] = registration_pair();
  for (const std::string& method : methods(false)) {
    OdometryParams params;
    params.method = method;
    cuda::CudaBackend first(0, 0);
    const RegistrationResult a = register_scans(first, target, source, Eigen::Isometry3d::Identity(), params);
    for (int repeat = 0; repeat < 3; ++repeat) {
      cuda::CudaBackend fresh(0, 0);
      cuda::CudaBackend& backend = repeat == 0 ? first : fresh;
      const RegistrationResult b = register_scans(backend, target, source, Eigen::Isometry3d::Identity(), params);
      EXPECT_EQ(std::memcmp(a.T_target_source.matrix().data(), b.T_target_source.matrix().data(),
                            sizeof(double) * 16),
                0)
          << method << " repeat " << repeat;
      EXPECT_EQ(std::memcmp(a.H.data(), b.H.data(), sizeof(double) * 36), 0) << method;
      EXPECT_EQ(a.error, b.error) << method;
    }
  }
}

// Relative motions of consecutive frames on both backends.
void expect_same_odometry(const std::vector<PointCloud>& frames, const std::string& method, const std::string& what) {
  cpu::CpuBackend cpu;
  cuda::CudaBackend gpu(0, 0);
  OdometryParams params;
  params.method = method;
  Odometry a(cpu, params), b(gpu, params);
  Eigen::Isometry3d prev_a = Eigen::Isometry3d::Identity(), prev_b = prev_a;
  double worst_t = 0.0, worst_r = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameResult ra = a.add_frame(frames[i], 0.1 * double(i));
    const FrameResult rb = b.add_frame(frames[i], 0.1 * double(i));
    const test::PoseError e = test::pose_error(prev_a.inverse() * ra.T_world_frame, prev_b.inverse() * rb.T_world_frame);
    worst_t = std::max(worst_t, e.translation);
    worst_r = std::max(worst_r, e.rotation_deg);
    prev_a = ra.T_world_frame;
    prev_b = rb.T_world_frame;
  }
  EXPECT_LT(worst_t, 1e-3) << what << " " << method;
  EXPECT_LT(worst_r, 0.005) << what << " " << method;
  std::printf("%-28s %-5s %zu frames: relative motions differ by at most %.3g m, %.3g deg\n", what.c_str(),
              method.c_str(), frames.size(), worst_t, worst_r);
}

TEST(CudaRegistration, KittiOdometryMatchesTheCpu) {
  CANYON_REQUIRE_GPU();
  CANYON_REQUIRE_DATA("kitti_hdl64_seq8");
  std::vector<PointCloud> frames;
  for (int i = 0; i < 8; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.bin", i);
    frames.push_back(read_scan(test::data_dir() / "kitti_hdl64_seq8/velodyne" / name));
  }
  for (const std::string& method : methods(false)) expect_same_odometry(frames, method, "KITTI HDL-64E");
}

TEST(CudaRegistration, SimulatedDriveOdometryMatchesTheCpu) {
  CANYON_REQUIRE_GPU();
  const test::SyntheticScene scene = test::make_street_scene(7);
  test::SweepParams sweep;
  sweep.range_noise = 0.01;
  std::vector<PointCloud> frames;
  for (int i = 0; i < 12; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(1.2 * i, 0.1 * std::sin(0.3 * i), 1.8);
    T.linear() = Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    sweep.seed = uint32_t(100 + i);
    frames.push_back(test::scan_scene(scene, T, sweep));
  }
  for (const std::string& method : methods(false)) expect_same_odometry(frames, method, "simulated HDL-32E drive");
}

}  // namespace
}  // namespace canyon
