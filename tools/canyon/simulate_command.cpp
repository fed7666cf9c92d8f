// canyon simulate: an urban-canyon drive with exact ground truth, written as a sequence (issue 3).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "tools/canyon/commands.hpp"
#include "tools/canyon/progress.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::cli {
namespace {

struct SimulateOptions {
  std::string preset = "canyon";
  std::size_t frames = 100;
  uint64_t seed = 1;
  std::string sensor = "hdl32e";
  std::string trajectory, calibration, output;
  bool no_distortion = false;
  std::size_t stride = 1;
  bool handheld = false;
};

int run(const SimulateOptions& o) {
  sim::SimulationOptions options;
  options.preset = sim::preset_by_name(o.preset);
  options.frames = o.frames;
  options.seed = o.seed;
  options.sensor = o.sensor;
  if (!o.trajectory.empty()) options.trajectory = o.trajectory;
  if (!o.calibration.empty()) options.calibration = o.calibration;
  options.distortion = !o.no_distortion;
  options.stride = o.stride;
  options.handheld = o.handheld;
  options.output = o.output;
  std::unique_ptr<Progress> progress;
  sim::run_simulation(options, [&](const sim::SimulationProgress& p) {
    if (!progress) progress = std::make_unique<Progress>("simulate", p.frames_total);
    if (p.frames_done > 0) progress->update(p.frames_done);
  });
  if (progress) progress->finish();
  std::fprintf(stderr, "simulate: wrote %s\n", o.output.c_str());
  return 0;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub =
      app.add_subcommand("simulate", "simulate a LiDAR drive through a generated city, with exact ground truth");
  sub->add_option("--preset", o->preset, "open, canyon, corridor or viaduct")
      ->check(CLI::IsMember({"open", "canyon", "corridor", "viaduct"}))
      ->capture_default_str();
  // At most a million sweeps (28 hours at 10 Hz, ~1.5 TB of scans): more is a typing error, not a drive.
  sub->add_option("--frames", o->frames, "number of sweeps (1 to 1000000)")
      ->check(CLI::Range(std::size_t(1), std::size_t(1000000)))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the city, the traffic and the noise")->capture_default_str();
  sub->add_option("--sensor", o->sensor, "hdl32e, vlp16 or hdl64e")
      ->check(CLI::IsMember({"hdl32e", "vlp16", "hdl64e"}))
      ->capture_default_str();
  sub->add_option("--trajectory", o->trajectory, "drive along this KITTI or TUM trajectory (LiDAR frame)")
      ->check(CLI::ExistingFile);
  sub->add_option("--calib", o->calibration, "KITTI calib with Tr: the trajectory is in camera-0 frame")
      ->check(CLI::ExistingFile);
  sub->add_flag("--no-distortion", o->no_distortion, "freeze the sensor and the traffic at each sweep's start");
  sub->add_option("--stride", o->stride, "keep every N-th sweep (5: 10 Hz sweeps become 2 Hz keyframes)")
      ->check(CLI::Range(std::size_t(1), std::size_t(1000)))
      ->capture_default_str();
  sub->add_flag("--handheld", o->handheld, "shake the sensor as a hand would (20-90 deg/s about every axis)");
  sub->add_option("-o,--output", o->output, "sequence directory to write")->required();
  return [o] { return run(*o); };
}

}  // namespace canyon::cli
