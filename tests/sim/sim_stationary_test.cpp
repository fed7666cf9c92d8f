// A sensor standing still must not drift (issue 12): the open preset's ego (seed 2) waits for its first 0.6 s
// while the traffic around it moves, and every point-wise method reports under 2 mm and 0.01 deg a frame there.
#include <gtest/gtest.h>

#include "core/math/se3.hpp"
#include "core/odometry/odometry.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

TEST(SimStationary, NoPhantomMotionWhileTheEgoWaits) {
  SimulationOptions options;
  options.preset = Preset::kOpen;
  options.frames = 7;
  options.seed = 2;
  Simulation sim(options);
  std::vector<Frame> frames;
  for (std::size_t k = 0; k < options.frames; ++k) frames.push_back(sim.simulate_frame(k));
  for (std::size_t k = 1; k < frames.size(); ++k) {
    ASSERT_LT(translation_norm(frames[k - 1].record.pose.inverse() * frames[k].record.pose), 1e-6)
        << "the ego no longer waits at frame " << k;
  }
  cpu::CpuBackend backend(2);
  for (const Method& method : registered_methods()) {
    if (!is_point_wise(method)) continue;
    Odometry odometry(backend, defaults_for(method.name));
    Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
    double worst_mm = 0.0, worst_deg = 0.0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const FrameResult r = odometry.add_frame(frames[k].cloud, sim.stamp(k));
      const Eigen::Isometry3d step = last.inverse() * r.T_world_frame;
      last = r.T_world_frame;
      worst_mm = std::max(worst_mm, 1000.0 * translation_norm(step));
      worst_deg = std::max(worst_deg, rotation_angle(step) * 180.0 / M_PI);
    }
    std::printf("%-8s largest motion a frame while still: %.3f mm, %.5f deg\n", method.name.c_str(), worst_mm,
                worst_deg);
    EXPECT_LT(worst_mm, 2.0) << method.name;
    EXPECT_LT(worst_deg, 0.01) << method.name;
  }
}

}  // namespace
}  // namespace canyon::sim
