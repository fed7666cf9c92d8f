// A long simulated drive through canyon::Odometry, the code `canyon odometry` runs, with the process's resident
// memory sampled every few frames: memory that grows frame after frame shows as a slope after the warm-up.
// Frames are simulated in-process (tools/sim) and never written; the CSV gets a row per sample.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "benchmarks/soak/memory_samples.hpp"
#include "core/math/se3.hpp"
#include "core/odometry/frame_health.hpp"
#include "core/odometry/odometry.hpp"
#include "core/types/error.hpp"
#include "tools/backends/backend_factory.hpp"
#include "tools/sim/simulator.hpp"
#ifdef CANYON_HAVE_CUDA
#include "cuda/cuda_backend.hpp"
#endif

namespace {

using Clock = std::chrono::steady_clock;
using canyon::bench::MemorySample;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The CUDA backend's pool in use (what canyon holds on the card; the pool keeps freed blocks for reuse, so this
// is the figure a leak would raise), in MB; -1 for a backend without such a hook.
double device_mb(canyon::Backend& backend) {
#ifdef CANYON_HAVE_CUDA
  if (auto* gpu = dynamic_cast<canyon::cuda::CudaBackend*>(&backend)) {
    return double(gpu->device_bytes_in_use()) / (1024.0 * 1024.0);
  }
#endif
  (void)backend;
  return -1.0;
}

struct Options {
  std::string method = "gicp", backend = "cpu", preset = "canyon", sensor = "hdl32e", csv = "soak.csv";
  std::size_t frames = 10000, every = 100, warmup = 500;
  int threads = 0;
  uint64_t seed = 1;
  bool scan_to_model = false;
  bool simulate_only = false;  // the control: the simulator's own memory, without the odometry
};

struct Tally {
  std::size_t skipped = 0, verdicts[4] = {0, 0, 0, 0};
  double odometry_ms = 0.0, simulation_ms = 0.0;  // after the warm-up
  double path_m = 0.0;
};

void print_summary(const Options& o, const std::vector<MemorySample>& samples, const Tally& t,
                   const Eigen::Isometry3d& drift) {
  const auto warm = std::find_if(samples.begin(), samples.end(), [&](const MemorySample& s) { return s.frame >= o.warmup; });
  if (warm == samples.end()) {
    std::printf("fewer frames than the warm-up (%zu): no summary\n", o.warmup);
    return;
  }
  const MemorySample& end = samples.back();
  const double measured = double(end.frame - std::min(end.frame, o.warmup));
  // Trajectory holds a stamp and an Isometry3d a frame; its vectors double their capacity as they fill.
  const double trajectory_kb = 1000.0 * double(sizeof(double) + sizeof(Eigen::Isometry3d)) / 1024.0;
  if (o.simulate_only) {
    std::printf("bench_soak: the simulator alone, %s preset, %s, %zu frames, seed %llu\n", o.preset.c_str(),
                o.sensor.c_str(), end.frame, static_cast<unsigned long long>(o.seed));
  } else {
    std::printf("bench_soak: %s %s, %s backend, %s preset, %s, %zu frames, seed %llu\n", o.method.c_str(),
                o.scan_to_model ? "scan-to-model" : "scan-to-scan", o.backend.c_str(), o.preset.c_str(),
                o.sensor.c_str(), end.frame, static_cast<unsigned long long>(o.seed));
  }
  std::printf("rss: %.1f MB at frame %zu, %.1f MB at frame %zu (%+.1f MB)\n", warm->rss_mb, warm->frame, end.rss_mb,
              end.frame, end.rss_mb - warm->rss_mb);
  std::printf("rss slope from frame %zu: %.1f KB per 1000 frames (the trajectory's own: %.1f KB per 1000 frames)\n",
              o.warmup, canyon::bench::rss_slope_kb_per_1000(samples, o.warmup), trajectory_kb);
  if (end.device_mb >= 0) {
    std::printf("device pool in use: %.1f MB at frame %zu, %.1f MB at frame %zu\n", warm->device_mb, warm->frame,
                end.device_mb, end.frame);
  } else {
    std::printf("device memory: not sampled (the %s backend has no device pool)\n", o.backend.c_str());
  }
  if (measured > 0) {
    std::printf("ms per frame after the warm-up: odometry %.2f, simulation %.2f\n", t.odometry_ms / measured,
                t.simulation_ms / measured);
  }
  if (o.simulate_only) return;
  std::printf("frames: %zu ok, %zu degenerate, %zu recovered, %zu failed, %zu skipped\n", t.verdicts[0],
              t.verdicts[1], t.verdicts[2], t.verdicts[3], t.skipped);
  std::printf("end-point drift: %.2f m over %.0f m driven (%.2f%%), %.2f deg\n", canyon::translation_norm(drift),
              t.path_m, t.path_m > 0 ? 100.0 * canyon::translation_norm(drift) / t.path_m : 0.0,
              canyon::rotation_angle(drift) * 180.0 / M_PI);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_soak: a long simulated drive through canyon::Odometry, resident memory sampled as it runs"};
  Options o;
  app.add_option("--method", o.method, "registration method")->capture_default_str();
  app.add_option("--backend", o.backend, "cpu or cuda")->capture_default_str();
  app.add_option("--threads", o.threads, "CPU threads (0: OpenMP's default)")->capture_default_str();
  app.add_option("--frames", o.frames, "frames to run")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_flag("--scan-to-model", o.scan_to_model, "register to the local map of keyframes");
  app.add_flag("--simulate-only", o.simulate_only, "simulate the frames and skip the odometry (the control run)");
  app.add_option("--every", o.every, "frames between memory samples")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "frames before the slope is measured")->capture_default_str();
  app.add_option("--preset", o.preset, "simulator preset: open, canyon, corridor or viaduct")->capture_default_str();
  app.add_option("--sensor", o.sensor, "hdl32e, vlp16 or hdl64e")->capture_default_str();
  app.add_option("--seed", o.seed, "simulator seed")->capture_default_str();
  app.add_option("--csv", o.csv, "samples: frame,rss_mb,ms_per_frame,device_mb")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    canyon::sim::SimulationOptions sim_options;
    sim_options.preset = canyon::sim::preset_by_name(o.preset);
    sim_options.sensor = o.sensor;
    sim_options.frames = o.frames;
    sim_options.seed = o.seed;
    const auto build_start = Clock::now();
    canyon::sim::Simulation simulation(sim_options);
    // The world (city and traffic along the whole drive) is built up front; its memory is in every sample.
    std::fprintf(stderr, "bench_soak: world built in %.1f s, rss %.1f MB\n", ms_since(build_start) / 1e3,
                 canyon::bench::resident_mb());

    const std::unique_ptr<canyon::Backend> backend =
        canyon::make_backend(canyon::parse_backend_kind(o.backend), o.threads);
    canyon::OdometryParams params = canyon::defaults_for(o.method);
    params.scan_to_model = params.scan_to_model || o.scan_to_model;  // the method's default, or the flag
    o.scan_to_model = params.scan_to_model;
    canyon::Odometry odometry(*backend, params);

    std::FILE* csv = std::fopen(o.csv.c_str(), "w");
    if (!csv) throw canyon::InputError("cannot write " + o.csv);
    std::fprintf(csv, "frame,rss_mb,ms_per_frame,device_mb\n");
    std::vector<MemorySample> samples;
    Tally tally;
    Eigen::Isometry3d first_truth = Eigen::Isometry3d::Identity(), last_truth = first_truth, last_estimate = first_truth;
    double interval_ms = 0.0;
    const auto start = Clock::now();
    for (std::size_t k = 0; k < simulation.frames(); ++k) {
      const auto sim_start = Clock::now();
      const canyon::sim::Frame frame = simulation.simulate_frame(k);
      const double sim_ms = ms_since(sim_start);
      const auto odo_start = Clock::now();
      try {
        if (!o.simulate_only) {
          const canyon::FrameResult r = odometry.add_frame(frame.cloud, frame.record.stamp);
          ++tally.verdicts[static_cast<int>(r.health.verdict)];
          last_estimate = r.T_world_frame;
        }
      } catch (const canyon::InputError& e) {
        ++tally.skipped;  // run_sequence skips such a scan too
        std::fprintf(stderr, "bench_soak: frame %zu skipped: %s\n", k, e.what());
      }
      const double odo_ms = ms_since(odo_start);
      interval_ms += odo_ms;
      if (k >= o.warmup) {
        tally.odometry_ms += odo_ms;
        tally.simulation_ms += sim_ms;
      }
      if (k == 0) first_truth = frame.record.pose;
      if (k > 0) tally.path_m += canyon::translation_norm(last_truth.inverse() * frame.record.pose);
      last_truth = frame.record.pose;

      const std::size_t done = k + 1;
      if (done % o.every != 0 && done != simulation.frames()) continue;
      const std::size_t since = done - (samples.empty() ? 0 : samples.back().frame);
      samples.push_back({done, canyon::bench::resident_mb(), interval_ms / double(since), device_mb(*backend)});
      interval_ms = 0.0;
      const MemorySample& s = samples.back();
      std::fprintf(csv, "%zu,%.3f,%.3f,", s.frame, s.rss_mb, s.ms_per_frame);
      if (s.device_mb >= 0) std::fprintf(csv, "%.3f", s.device_mb);
      std::fprintf(csv, "\n");
      std::fflush(csv);
      const double rate = double(done) / (ms_since(start) / 1e3);
      std::fprintf(stderr, "bench_soak: %zu/%zu frames, %.1f frames/s, %.0f s left, rss %.1f MB, %.1f ms/frame\n",
                   done, simulation.frames(), rate, double(simulation.frames() - done) / rate, s.rss_mb,
                   s.ms_per_frame);
    }
    std::fclose(csv);
    print_summary(o, samples, tally, (first_truth.inverse() * last_truth).inverse() * last_estimate);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_soak: %s\n", e.what());
    return 1;
  }
  return 0;
}
