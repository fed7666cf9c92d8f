// The per-frame verdict on simulated drives: every frame of the corridor preset (flat walls along one street)
// is degenerate, every frame of the canyon preset ok, with gicp on 2 threads.
#include <gtest/gtest.h>

#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

std::vector<FrameResult> run(Preset preset, std::size_t frames) {
  SimulationOptions options;
  options.preset = preset;
  options.frames = frames;
  options.seed = 2;
  Simulation sim(options);
  cpu::CpuBackend backend(2);
  OdometryParams params;
  params.method = "gicp";
  Odometry odometry(backend, params);
  std::vector<FrameResult> out;
  for (std::size_t k = 0; k < frames; ++k) out.push_back(odometry.add_frame(sim.simulate_frame(k).cloud, sim.stamp(k)));
  return out;
}

TEST(SimFrameHealth, CorridorFramesAreDegenerateCanyonFramesOk) {
  const auto corridor = run(Preset::kCorridor, 8);
  for (std::size_t k = 1; k < corridor.size(); ++k) {
    EXPECT_EQ(corridor[k].health.verdict, FrameVerdict::kDegenerate) << "corridor frame " << k;
    EXPECT_NE(corridor[k].health.reason.find("translation weakly constrained"), std::string::npos);
  }
  const auto canyon = run(Preset::kCanyon, 8);
  for (std::size_t k = 0; k < canyon.size(); ++k) {
    EXPECT_EQ(canyon[k].health.verdict, FrameVerdict::kOk) << "canyon frame " << k << ": " << canyon[k].health.reason;
  }
}

}  // namespace
}  // namespace canyon::sim
