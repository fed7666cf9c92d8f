// Per-stage time of one new frame on the real HDL-32E pair (../shared/data/fast_gicp_pair), for every
// registered method at 1 and 2 threads (leaf 0.25 m, k = 10, max correspondence 1 m, voxel 1 m), with the
// pose's distance from relative.txt, and the heap blocks a frame allocates once warm. Peers run in the same
// process in bench_pcl (PCL's G-ICP and NDT).
// Usage: bench_real_pair [DATA_DIR] [REPEATS] [METHOD...]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "benchmarks/registration/frame_step.hpp"
#include "benchmarks/support/heap_allocations.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/pose_error.hpp"

using namespace canyon;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}


}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("CANYON_DATA");
  const std::filesystem::path data = argc > 1 ? argv[1] : (env ? env : "../shared/data");
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 30;
  const PointCloud target = read_scan(data / "fast_gicp_pair/251370668.pcd");
  const PointCloud source = read_scan(data / "fast_gicp_pair/251371071.pcd");
  std::printf("real HDL-32E pair: %zu and %zu points, %d repeats, median ms per new frame\n", target.size(),
              source.size(), repeats);
  const Eigen::Isometry3d reference = read_transform(data / "fast_gicp_pair/relative.txt");
  std::printf("%-8s %3s %10s %8s %8s %8s %8s %6s %9s %9s %7s\n", "method", "thr", "preprocess", "features", "optimize",
              "map", "total", "iters", "vs ref cm", "deg", "allocs");
  std::vector<std::string> only(argv + std::min(argc, 3), argv + argc);
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m)) continue;  // the frame step registers whole scans
    if (!only.empty() && std::find(only.begin(), only.end(), m.name) == only.end()) continue;
    for (int threads : {1, 2}) {
      cpu::CpuBackend backend(threads);
      OdometryParams params;
      params.method = m.name;
      const FrameStep step(backend, params);
      const auto prepared = bench::prepare_target(step, target);
      std::vector<double> pre, feat, opt, map, total, allocations;
      int iterations = 0;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      for (int r = 0; r < repeats + 3; ++r) {
        const std::size_t allocated_before = bench::heap_allocations();
        const bench::TimedFrame s = bench::run_frame_step(step, *prepared, source, Eigen::Isometry3d::Identity());
        const std::size_t allocated = bench::heap_allocations() - allocated_before;
        pose = s.T_target_source;
        if (r < 3) continue;  // warm-up
        pre.push_back(s.times.preprocess);
        feat.push_back(s.times.features);
        opt.push_back(s.times.optimize);
        map.push_back(s.times.map);
        total.push_back(s.times.total);
        allocations.push_back(double(allocated));
        iterations = s.iterations;
      }
      const test::PoseError e = test::pose_error(reference, pose);
      std::printf("%-8s %3d %10.2f %8.2f %8.2f %8.2f %8.2f %6d %9.2f %9.3f %7.0f\n", m.name.c_str(), threads,
                  median(pre), median(feat), median(opt), median(map), median(total), iterations,
                  100.0 * e.translation, e.rotation_deg, median(allocations));
    }
  }
  return 0;
}
