// Cost against scan size: the frame step the odometry runs (benchmarks/registration/frame_step.hpp) on sweeps of
// the tests' synthetic street from 16 to 256 rings, about 10k to 1M raw points a scan, timed by stage. Printed
// per frame, per raw point (the downsampling's input) and per downsampled point (what the covariances, the
// registration and the next target work on), so a stage whose cost per point grows with the size shows.
// glibc's default heap is what `canyon odometry` runs with; --steady-heap keeps freed memory (steady_heap.hpp).
// Usage: bench_cost_vs_size [--methods gicp,vgicp] [--threads 1] [--repeats 5] [--leaf 0.25] [--steady-heap]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "benchmarks/registration/frame_step.hpp"
#include "tools/canyon/steady_heap.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/synthetic_scene.hpp"

using namespace canyon;

namespace {

struct Pattern {
  int rings, columns;
};

// Ring counts and columns for ~10k, 30k, 100k, 300k and 1M raw points on the street (some rays miss).
constexpr Pattern kPatterns[] = {{16, 900}, {32, 1300}, {64, 2000}, {128, 3000}, {256, 5000}};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_cost_vs_size: time per frame and per point of each stage, 10k to 1M raw points a scan"};
  std::vector<std::string> methods{"gicp", "vgicp"};
  int threads = 1, repeats = 5;
  float leaf = 0.25f;
  bool steady_heap = false;
  app.add_option("--methods", methods, "point-wise methods")->delimiter(',')->capture_default_str();
  app.add_option("--threads", threads, "CPU threads")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--repeats", repeats, "timed frames per size (after one warm-up)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--leaf", leaf, "downsampling leaf, m")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("--steady-heap", steady_heap, "keep freed memory instead of glibc's default trimming");
  CLI11_PARSE(app, argc, argv);
  if (steady_heap) keep_freed_memory();

  const test::SyntheticScene scene = test::make_street_scene(7);
  Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
  T_world_target.translation() = Eigen::Vector3d(0.0, 0.0, 1.8);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = Eigen::Vector3d(1.0, 0.05, 0.0);
  motion.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::printf("synthetic street, 1 m and 0.57 deg between the scans, leaf %.2f m, %d thread(s), median of %d frames, "
              "%s\n", leaf, threads, repeats, steady_heap ? "freed memory kept" : "glibc's default heap");
  std::printf("%-6s %9s %8s | %10s %9s %9s %8s %8s | %9s %9s | %8s %8s\n", "method", "raw", "down", "preprocess",
              "features", "optimize", "map", "total ms", "ns/raw pt", "ns/down pt", "iters", "err cm");
  for (const std::string& method : methods) {
    for (const Pattern& p : kPatterns) {
      test::SweepParams sweep;
      sweep.rings = p.rings;
      sweep.columns = p.columns;
      sweep.range_noise = 0.01;
      sweep.seed = 1;
      const PointCloud target = test::scan_scene(scene, T_world_target, sweep);
      sweep.seed = 2;
      const PointCloud source = test::scan_scene(scene, T_world_target * motion, sweep);

      cpu::CpuBackend backend(threads);
      OdometryParams params;
      params.method = method;
      params.downsample.leaf = leaf;
      const FrameStep step(backend, params);
      const auto prepared = bench::prepare_target(step, target);
      const std::size_t down = step.run(source, nullptr, Eigen::Isometry3d::Identity()).points;
      std::vector<double> pre, feat, opt, map, total;
      bench::TimedFrame last{};
      for (int r = 0; r <= repeats; ++r) {
        last = bench::run_frame_step(step, *prepared, source, Eigen::Isometry3d::Identity());
        if (r == 0) continue;  // warm-up
        pre.push_back(last.times.preprocess);
        feat.push_back(last.times.features);
        opt.push_back(last.times.optimize);
        map.push_back(last.times.map);
        total.push_back(last.times.total);
      }
      const double error_cm = 100.0 * test::pose_error(motion, last.T_target_source).translation;
      std::printf("%-6s %9zu %8zu | %10.2f %9.2f %9.2f %8.2f %8.2f | %9.1f %9.1f | %8d %8.2f\n", method.c_str(),
                  source.size(), down, median(pre), median(feat), median(opt), median(map), median(total),
                  1e6 * median(pre) / double(source.size()),
                  1e6 * (median(feat) + median(opt) + median(map)) / double(down), last.iterations, error_cm);
      std::fflush(stdout);
    }
  }
  return 0;
}
