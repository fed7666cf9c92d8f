// The spine's registration on simulated drives: G-ICP on consecutive static frames recovers the exact
// ground-truth motion, the spine's deskew undoes the simulated distortion (same time convention), and a
// corridor shows up in the degeneracy signal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/odometry/deskew.hpp"
#include "core/odometry/register_scans.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/sim/sim_test_support.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct Error {
  double translation, rotation_deg;
};

Error error_between(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const Eigen::Isometry3d d = truth.inverse() * estimate;
  return {d.translation().norm(), rotation_angle(d) * kDeg};
}

std::vector<Frame> simulate(Preset preset, const std::string& sensor, std::size_t frames, uint64_t seed,
                            bool distortion) {
  SimulationOptions options;
  options.preset = preset;
  options.sensor = sensor;
  options.frames = frames;
  options.seed = seed;
  options.distortion = distortion;
  Simulation sim(options);
  std::vector<Frame> out;
  for (std::size_t k = 0; k < frames; ++k) out.push_back(sim.simulate_frame(k));
  return out;
}

Eigen::Isometry3d truth_between(const Frame& a, const Frame& b) { return a.record.pose.inverse() * b.record.pose; }

// G-ICP from the ground-truth motion on consecutive frames; the worst error over the pairs.
Error worst_gicp_error(const std::vector<Frame>& frames, bool deskew_with_truth, const char* what) {
  cpu::CpuBackend backend(0);
  const OdometryParams params;  // G-ICP with the spine's defaults
  Error worst{0.0, 0.0};
  for (std::size_t k = 0; k + 2 < frames.size(); ++k) {
    PointCloud target = test::static_points(frames[k].cloud), source = test::static_points(frames[k + 1].cloud);
    if (deskew_with_truth) {
      target = deskew(target, truth_between(frames[k], frames[k + 1]), 0.1);
      source = deskew(source, truth_between(frames[k + 1], frames[k + 2]), 0.1);
    }
    const Eigen::Isometry3d truth = truth_between(frames[k], frames[k + 1]);
    const RegistrationResult r = register_scans(backend, target, source, truth, params);
    const Error e = error_between(r.T_target_source, truth);
    std::printf("%s, frames %zu-%zu: moved %.3f m, G-ICP off by %.4f m and %.4f deg\n", what, k, k + 1,
                truth.translation().norm(), e.translation, e.rotation_deg);
    EXPECT_TRUE(r.converged) << what;
    worst = {std::max(worst.translation, e.translation), std::max(worst.rotation_deg, e.rotation_deg)};
  }
  return worst;
}

TEST(Registration, GicpOnConsecutiveStaticFramesRecoversTheGroundTruthMotion) {
  for (const Preset preset : {Preset::kOpen, Preset::kCanyon}) {
    const std::string name = preset_name(preset);
    const Error dense = worst_gicp_error(simulate(preset, "hdl64e", 4, 12, false), false, (name + " hdl64e").c_str());
    EXPECT_LT(dense.translation, 0.01) << name;
    EXPECT_LT(dense.rotation_deg, 0.05) << name;
    // The HDL-32E's rings are 4/3 degrees apart: with 0.25 m voxels and 10 neighbours, covariances on the
    // ground follow the rings, and G-ICP keeps a rotation bias of a few hundredths of a degree even on
    // noise-free scans.
    const Error sparse = worst_gicp_error(simulate(preset, "hdl32e", 4, 12, false), false, (name + " hdl32e").c_str());
    EXPECT_LT(sparse.translation, 0.01) << name;
    EXPECT_LT(sparse.rotation_deg, 0.15) << name;
  }
}

TEST(Registration, SpineDeskewUndoesTheSimulatedDistortion) {
  // Seed 12 drives straight at about 10 m/s, seed 4 turns a corner at 5 m/s (3 degrees a frame). Deskewed
  // by the spine with the true motion, distorted frames register as well as frozen ones.
  for (const uint64_t seed : {12, 4}) {
    const std::string what = "open hdl64e, seed " + std::to_string(seed) + ", deskewed";
    const Error e = worst_gicp_error(simulate(Preset::kOpen, "hdl64e", 4, seed, true), true, what.c_str());
    EXPECT_LT(e.translation, 0.03) << what;
    EXPECT_LT(e.rotation_deg, 0.1) << what;
  }
}

double mean_degeneracy_signal(Preset preset) {
  cpu::CpuBackend backend(0);
  const OdometryParams params;
  const std::vector<Frame> frames = simulate(preset, "hdl32e", 4, 6, false);
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < frames.size(); ++k) {
    const Eigen::Isometry3d truth = truth_between(frames[k], frames[k + 1]);
    sum += register_scans(backend, frames[k].cloud, frames[k + 1].cloud, truth, params).min_eigenvalue_translation;
  }
  return sum / double(frames.size() - 1);
}

TEST(Registration, CorridorLowersTheDegeneracySignal) {
  const double corridor = mean_degeneracy_signal(Preset::kCorridor);
  const double open = mean_degeneracy_signal(Preset::kOpen);
  std::printf("smallest eigenvalue of the translation block of H: corridor %.4g, open %.4g\n", corridor, open);
  EXPECT_LT(corridor, 0.5 * open);
}

}  // namespace
}  // namespace canyon::sim
