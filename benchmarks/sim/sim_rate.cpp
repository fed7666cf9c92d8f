// Simulation rate, in frames per second including writing the scans, at each requested thread count,
// with the wall and CPU time (all threads) spent casting and writing per frame: on a shared machine the
// CPU times tell what the frame costs. The world (city, traffic, BVH) is built once per run and timed
// apart.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <cstdio>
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
  std::printf("%-8s %-7s %7s %7s %8s %10s %8s %8s %8s %8s %9s\n", "preset", "sensor", "threads", "frames", "build s",
              "points/fr", "cast ms", "cpu ms", "write ms", "cpu ms", "frames/s");
  for (const int n : threads) {
    omp_set_num_threads(n);
    const auto build_start = Clock::now();
    canyon::sim::Simulation simulation(options);
    const canyon::sim::SequenceWriter writer(output);
    const double build = seconds_since(build_start);
    double cast = 0.0, write = 0.0, cast_cpu = 0.0, write_cpu = 0.0;
    std::size_t points = 0;
    const auto start = Clock::now();
    for (std::size_t k = 0; k < simulation.frames(); ++k) {
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds();
      const canyon::sim::Frame frame = simulation.simulate_frame(k);
      const auto t1 = Clock::now();
      const double c1 = cpu_seconds();
      writer.write_scan(k, frame.cloud);
      cast += std::chrono::duration<double>(t1 - t0).count();
      write += seconds_since(t1);
      cast_cpu += c1 - c0;
      write_cpu += cpu_seconds() - c1;
      points += frame.cloud.size();
    }
    const double total = seconds_since(start);
    const double count = double(simulation.frames());
    std::printf("%-8s %-7s %7d %7zu %8.2f %10.0f %8.1f %8.1f %8.1f %8.1f %9.1f\n", preset.c_str(), sensor.c_str(), n,
                simulation.frames(), build, double(points) / count, 1e3 * cast / count, 1e3 * cast_cpu / count,
                1e3 * write / count, 1e3 * write_cpu / count, count / total);
  }
  std::filesystem::remove_all(output);
  return 0;
}
