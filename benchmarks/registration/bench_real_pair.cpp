// Per-stage time of one new frame on the real HDL-32E pair (../shared/data/fast_gicp_pair), for every
// registered method at 1 and 2 threads, beside small_gicp's figures measured on the same kind of 2-core
// machine (leaf 0.25 m, k = 10, max correspondence 1 m, VGICP voxel 1 m).
// Usage: bench_real_pair [DATA_DIR] [REPEATS] [METHOD...]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include "benchmarks/registration/frame_step.hpp"
#include "core/io/scan_io.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"

using namespace canyon;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// small_gicp's ms per new frame on 1 and 2 threads (the brief's bar).
const std::map<std::string, std::pair<double, double>> kSmallGicp = {{"gicp", {18.0, 12.6}}, {"vgicp", {16.0, 12.6}}};

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("CANYON_DATA");
  const std::filesystem::path data = argc > 1 ? argv[1] : (env ? env : "../shared/data");
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 30;
  const PointCloud target = read_scan(data / "fast_gicp_pair/251370668.pcd");
  const PointCloud source = read_scan(data / "fast_gicp_pair/251371071.pcd");
  std::printf("real HDL-32E pair: %zu and %zu points, %d repeats, median ms per new frame\n", target.size(),
              source.size(), repeats);
  std::printf("%-6s %3s %10s %8s %8s %8s %8s %6s %12s %8s\n", "method", "thr", "preprocess", "features", "optimize",
              "map", "total", "iters", "small_gicp", "speedup");
  std::vector<std::string> only(argv + std::min(argc, 3), argv + argc);
  for (const Method& m : registered_methods()) {
    if (!only.empty() && std::find(only.begin(), only.end(), m.name) == only.end()) continue;
    for (int threads : {1, 2}) {
      cpu::CpuBackend backend(threads);
      OdometryParams params;
      params.method = m.name;
      const auto prepared = bench::prepare_target(backend, target, params);
      std::vector<double> pre, feat, opt, map, total;
      int iterations = 0;
      for (int r = 0; r < repeats + 3; ++r) {
        const bench::FrameStep s =
            bench::run_frame_step(backend, *prepared, source, Eigen::Isometry3d::Identity(), params);
        if (r < 3) continue;  // warm-up
        pre.push_back(s.times.preprocess);
        feat.push_back(s.times.features);
        opt.push_back(s.times.optimize);
        map.push_back(s.times.map);
        total.push_back(s.times.total);
        iterations = s.iterations;
      }
      const auto base = kSmallGicp.find(m.name);
      const double t = median(total);
      if (base != kSmallGicp.end()) {
        const double b = threads == 1 ? base->second.first : base->second.second;
        std::printf("%-6s %3d %10.2f %8.2f %8.2f %8.2f %8.2f %6d %12.1f %7.2fx\n", m.name.c_str(), threads,
                    median(pre), median(feat), median(opt), median(map), t, iterations, b, b / t);
      } else {
        std::printf("%-6s %3d %10.2f %8.2f %8.2f %8.2f %8.2f %6d %12s %8s\n", m.name.c_str(), threads, median(pre),
                    median(feat), median(opt), median(map), t, iterations, "-", "-");
      }
    }
  }
  return 0;
}
