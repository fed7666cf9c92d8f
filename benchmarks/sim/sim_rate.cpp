// Simulation rate of `canyon simulate`, in frames per second including writing the scans (run_simulation
// end to end, the world's construction excluded), at each requested thread count; then what one frame
// costs, casting and writing apart, in wall and CPU time (all threads): on a shared machine the CPU times
// tell what the frame costs.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/sim/simulator.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU time of the whole process, every thread, in seconds.
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Breakdown {
  double points = 0, cast = 0, cast_cpu = 0, write = 0, write_cpu = 0;  // per frame
  std::size_t triangles = 0;                                            // of the static scene
};

// Casting and writing one after the other, each timed.
Breakdown time_stages(const canyon::sim::SimulationOptions& options) {
  canyon::sim::Simulation simulation(options);
  const canyon::sim::SequenceWriter writer(options.output);
  Breakdown b;
  for (std::size_t k = 0; k < simulation.frames(); ++k) {
    const auto t0 = Clock::now();
    const double c0 = cpu_seconds();
    const canyon::sim::Frame frame = simulation.simulate_frame(k);
    const auto t1 = Clock::now();
    const double c1 = cpu_seconds();
    writer.write_scan(k, frame.cloud);
    b.cast += std::chrono::duration<double>(t1 - t0).count();
    b.cast_cpu += c1 - c0;
    b.write += seconds_since(t1);
    b.write_cpu += cpu_seconds() - c1;
    b.points += double(frame.cloud.size());
  }
  const double n = double(simulation.frames());
  return {b.points / n,      1e3 * b.cast / n,      1e3 * b.cast_cpu / n,
          1e3 * b.write / n, 1e3 * b.write_cpu / n, simulation.scene().triangle_count()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"canyon_sim_benchmark: frames per second of the LiDAR simulator, writing included"};
  std::string preset = "canyon", sensor = "hdl32e";
  std::size_t frames = 100;
  std::vector<int> threads = {1, 2};
  std::string output = (std::filesystem::temp_directory_path() / "canyon_sim_benchmark").string();
  app.add_option("--preset", preset, "open, canyon, corridor or viaduct")->capture_default_str();
  app.add_option("--sensor", sensor, "hdl32e, vlp16 or hdl64e")->capture_default_str();
  app.add_option("--frames", frames, "frames per run")->capture_default_str();
  app.add_option("--threads", threads, "OpenMP thread counts to run")->capture_default_str();
  app.add_option("-o,--output", output, "scratch sequence directory (removed afterwards)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  canyon::sim::SimulationOptions options;
  options.preset = canyon::sim::preset_by_name(preset);
  options.sensor = sensor;
  options.frames = frames;
  options.output = output;
  std::printf("%-8s %-7s %9s %7s %7s %8s %10s %10s %8s %8s %8s %8s\n", "preset", "sensor", "triangles", "threads",
              "frames", "build s", "frames/s", "points/fr", "cast ms", "cpu ms", "write ms", "cpu ms");
  for (const int n : threads) {
    omp_set_num_threads(n);
    const auto start = Clock::now();
    double build = 0.0, run = 0.0;
    canyon::sim::run_simulation(options, [&](const canyon::sim::SimulationProgress& p) {
      if (p.frames_done == 0) build = seconds_since(start);
      run = p.elapsed_s;
    });
    const Breakdown b = time_stages(options);
    std::printf("%-8s %-7s %9zu %7d %7zu %8.2f %10.1f %10.0f %8.1f %8.1f %8.1f %8.1f\n", preset.c_str(), sensor.c_str(),
                b.triangles, n, frames, build, double(frames) / run, b.points, b.cast, b.cast_cpu, b.write,
                b.write_cpu);
  }
  std::filesystem::remove_all(output);
  return 0;
}
