// Moving objects against a robust kernel. On the 2 Hz hand-held open drive of seed 2 a bus keeps pace with
// the sensor: frames 42 and 56 (31 and 20 deg, 0.78 and 0.31 m from the previous frame) carry 2,000-3,000
// of its points, 3-5% of the scan. Registered from the ground truth itself, G-ICP and VGICP without a kernel
// slide 0.2-0.8 m towards zero motion, where the bus's two sweeps agree; without the moving points they stay
// within 2.5 cm. A kernel on the residuals alone, knowing nothing of the labels, puts them back.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/odometry/register_scans.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/sim/sim_test_support.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

struct Pair {
  Frame target, source;
  Eigen::Isometry3d truth;
};

std::vector<Pair> bus_pairs() {
  Simulation sim(test::handheld_two_hertz(Preset::kOpen, 57, 2));
  std::vector<Pair> pairs;
  for (std::size_t k : {42, 56}) {
    Pair p{sim.simulate_frame(k - 1), sim.simulate_frame(k), {}};
    p.truth = p.target.record.pose.inverse() * p.source.record.pose;
    pairs.push_back(std::move(p));
  }
  return pairs;
}

// How far the registration from the truth ends from it, in metres.
double offset(const Pair& pair, const std::string& method, RobustKernel kernel, bool static_only) {
  cpu::CpuBackend backend(0);
  OdometryParams params;
  params.method = method;
  params.robust_kernel = kernel;
  const PointCloud target = static_only ? test::static_points(pair.target.cloud) : pair.target.cloud;
  const PointCloud source = static_only ? test::static_points(pair.source.cloud) : pair.source.cloud;
  const RegistrationResult r = register_scans(backend, target, source, pair.truth, params);
  return (pair.truth.inverse() * r.T_target_source).translation().norm();
}

TEST(MovingObjects, ARobustKernelKeepsABusThatKeepsPaceFromPullingTheRegistration) {
  const std::vector<Pair> pairs = bus_pairs();
  const RobustKernel none{}, huber{RobustKernelType::kHuber, 0.3f}, geman{RobustKernelType::kGemanMcClure, 1.0f};
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    std::size_t moving = 0;
    for (uint8_t m : p.source.cloud.moving) moving += m;
    ASSERT_GT(moving, 1000u) << "the bus is in the source scan";
    for (const std::string method : {"gicp", "vgicp"}) {
      const double plain = offset(p, method, none, false), oracle = offset(p, method, none, true);
      const double h = offset(p, method, huber, false), g = offset(p, method, geman, false);
      std::printf("pair %zu %s: no kernel %.3f m, moving points removed %.3f m, huber 0.3 %.3f m, "
                  "geman-mcclure 1 %.3f m\n", i, method.c_str(), plain, oracle, h, g);
      EXPECT_GT(plain, 0.15) << "the bus pulls the plain least squares";
      EXPECT_LT(oracle, 0.03);
      EXPECT_LT(h, 0.03);
      EXPECT_LT(g, 0.03);
    }
  }
}

}  // namespace
}  // namespace canyon::sim
