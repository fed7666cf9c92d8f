// Poses are bit-identical with 1, 2 and 3 threads: the OpenMP backend sums over fixed chunks in a fixed order.
#include <gtest/gtest.h>

#include "core/registration/methods.hpp"

#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

Trajectory drive(int threads, const std::string& method, bool scan_to_model) {
  const test::SyntheticScene scene = test::make_street_scene(3);
  cpu::CpuBackend backend(threads);
  OdometryParams params;
  params.method = method;
  params.scan_to_model = scan_to_model;
  Odometry odometry(backend, params);
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(1.1 * i, 0.05 * i, 1.8);
    T.linear() = Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    test::SweepParams sweep;
    sweep.range_noise = 0.02;
    sweep.seed = 10 + i;
    odometry.add_frame(test::scan_scene(scene, T, sweep), 0.1 * i);
  }
  return odometry.trajectory();
}

TEST(Determinism, PosesBitIdenticalForAnyThreadCount) {
  for (const std::string& method : method_names()) {
    for (bool s2m : {false, true}) {
      const Trajectory a = drive(1, method, s2m), b = drive(2, method, s2m), c = drive(3, method, s2m);
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_TRUE(a.poses[i].matrix() == b.poses[i].matrix()) << method << " frame " << i << " 1 vs 2 threads";
        EXPECT_TRUE(a.poses[i].matrix() == c.poses[i].matrix()) << method << " frame " << i << " 1 vs 3 threads";
      }
    }
  }
}

}  // namespace
}  // namespace canyon
