// Scan-to-scan odometry over the 8 real KITTI HDL-64E scans (kitti_hdl64_seq8), for every registered method
// at 1 and 2 threads: per-stage median/mean/max ms per frame and frames per second. The configurations take
// turns, one whole run each, so that a shared machine's changing load falls on all of them alike.
// Usage: bench_kitti [DATA_DIR] [RUNS] [METHOD...]
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "benchmarks/registration/data_root.hpp"
#include "tools/canyon/steady_heap.hpp"
#include "benchmarks/registration/timing_summary.hpp"
#include "core/io/sequence.hpp"
#include "core/odometry/run_sequence.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"

namespace canyon::bench {
namespace {

constexpr int kWarmupRuns = 1;  // the first run also pulls the scans into the page cache

// Covariances only for the methods that use them, keyframe mapping only in scan-to-model odometry.
bool runs_stage(const OdometryParams& params, const std::string& stage) {
  if (stage == "features") return find_method(params.method).needs_covariances;
  if (stage == "mapping") return params.scan_to_model;
  return true;
}

// One method at one thread count, over all its timed runs.
struct Configuration {
  OdometryParams params;
  std::unique_ptr<cpu::CpuBackend> backend;
  std::array<std::vector<double>, kStageNames.size()> stage_ms;  // per registered frame
  std::vector<double> total_ms;
  double points = 0, iterations = 0;  // sums over the registered frames
  std::size_t frames = 0;             // registered frames
  std::size_t scans = 0;              // frames through the odometry
  double wall_seconds = 0;            // reading included
  double cpu_seconds = 0;             // of the process, all threads, reading included

  void run_once(const Sequence& sequence, bool timed) {
    const std::clock_t cpu_start = std::clock();
    const SequenceRun run = run_sequence(sequence, *backend, params);
    if (!timed) return;
    cpu_seconds += double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    wall_seconds += run.wall_seconds;
    scans += run.frames.size();
    // Frame 0 only builds its target: the per-frame figures are those of frames that register.
    for (std::size_t i = 1; i < run.frames.size(); ++i) {
      const FrameResult& f = run.frames[i];
      for (std::size_t s = 0; s < kStageNames.size(); ++s) stage_ms[s].push_back(stage_value(f.times, int(s)));
      total_ms.push_back(f.times.total);
      points += double(f.points);
      iterations += f.registration.iterations;
      ++frames;
    }
  }
};

int run(int argc, char** argv) {
  const std::filesystem::path dir = data_root(argc, argv) / "kitti_hdl64_seq8";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const std::vector<std::string> only(argv + std::min(argc, 3), argv + argc);
  for (const std::string& name : only) find_method(name);
  const Sequence sequence = open_sequence(dir);

  std::vector<Configuration> configurations;
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m)) continue;  // the frame step registers whole scans
    if (!only.empty() && std::find(only.begin(), only.end(), m.name) == only.end()) continue;
    for (int threads : {1, 2}) {
      Configuration c;
      c.params.method = m.name;
      c.backend = std::make_unique<cpu::CpuBackend>(threads);
      configurations.push_back(std::move(c));
    }
  }
  for (int r = 0; r < kWarmupRuns + runs; ++r) {
    for (Configuration& c : configurations) c.run_once(sequence, r >= kWarmupRuns);
  }

  std::printf("KITTI HDL-64E, %zu scans in %s, scan-to-scan odometry (default parameters), %d timed runs\n",
              sequence.scans.size(), dir.c_str(), runs);
  std::printf(
      "ms per frame over the frames that register (frame 0 has no target); stages that the method\n"
      "or the configuration does not run are left out\n\n");
  std::printf("%-6s %3s %-10s %8s %8s %8s\n", "method", "thr", "stage", "median", "mean", "max");
  for (const Configuration& c : configurations) {
    for (std::size_t s = 0; s < kStageNames.size(); ++s) {
      const TimingSummary t = summarize(c.stage_ms[s]);
      if (!runs_stage(c.params, kStageNames[s])) continue;
      std::printf("%-6s %3d %-10s %8.2f %8.2f %8.2f\n", c.params.method.c_str(), c.backend->threads(), kStageNames[s],
                  t.median, t.mean, t.max);
    }
  }

  std::printf(
      "\nframes per second: from the mean total (processing only) and from the wall time of whole runs\n"
      "(reading the scans included); cpu ms: the process's CPU time per scan, all threads, reading\n"
      "included (on a shared machine, less swayed by other processes than wall time)\n");
  std::printf("%-6s %3s %7s %8s %6s %10s %8s %10s %8s\n", "method", "thr", "frames", "points", "iters", "total ms",
              "fps", "fps (io)", "cpu ms");
  for (const Configuration& c : configurations) {
    const TimingSummary t = summarize(c.total_ms);
    std::printf("%-6s %3d %7zu %8.0f %6.1f %10.2f %8.1f %10.1f %8.1f\n", c.params.method.c_str(), c.backend->threads(),
                c.frames, c.points / double(c.frames), c.iterations / double(c.frames), t.mean, 1000.0 / t.mean,
                double(c.scans) / c.wall_seconds, 1000.0 * c.cpu_seconds / double(c.scans));
  }
  return 0;
}

}  // namespace
}  // namespace canyon::bench

int main(int argc, char** argv) {
  canyon::keep_freed_memory();
  try {
    return canyon::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_kitti: %s\n", e.what());
    return 1;
  }
}
