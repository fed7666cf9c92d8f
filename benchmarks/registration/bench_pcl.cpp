// PCL's G-ICP and NDT beside canyon's, in one process. First pcl::GeneralizedIterativeClosestPoint beside
// canyon's G-ICP on the same clouds: the real HDL-32E pair
// (fast_gicp_pair) and the consecutive KITTI HDL-64E pairs (kitti_hdl64_seq8). Both get the same raw scans,
// a 0.25 m voxel grid, k = 10 and a 1 m correspondence limit; each is timed per new frame (downsampling,
// covariances, registration and the new frame's search structure) in this one process, taking turns, so that
// both run under the same load. PCL 1.13's G-ICP is single-threaded; canyon runs at 1 and 2 threads.
// Then pcl::NormalDistributionsTransform beside canyon's ndt and ndt-omp on the real pair, each frame: voxel
// grid, align against the previous frame's voxel distributions, the new frame's own distributions.
// Usage: bench_pcl [DATA_DIR] [REPEATS]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "benchmarks/registration/data_root.hpp"
#include "benchmarks/registration/frame_step.hpp"
#include "benchmarks/registration/pcl_gicp_step.hpp"
#include "benchmarks/registration/pcl_ndt_step.hpp"
#include "tools/canyon/steady_heap.hpp"
#include "benchmarks/registration/timing_summary.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/pose_error.hpp"

namespace canyon::bench {
namespace {

constexpr int kWarmup = 2;  // the first PCL step also builds the target's tree and covariances

struct Pair {
  std::string name;
  PointCloud target, source;
};

std::vector<float> xyz_of(const PointCloud& cloud) {
  std::vector<float> xyz;
  xyz.reserve(3 * cloud.size());
  for (const Vec3f& p : cloud.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  return xyz;
}

RowMajorPose to_row_major(const Eigen::Isometry3d& T) {
  RowMajorPose m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[4 * r + c] = T.matrix()(r, c);
  return m;
}

Eigen::Isometry3d from_row_major(const RowMajorPose& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = m[4 * r + c];
  return T;
}

// CPU time of the calling thread, ms: a single-threaded step's cost, less swayed by other processes than wall.
double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// Median ms per new frame of canyon at 1 and 2 threads and of PCL, which take turns frame by frame so that
// a shared machine's changing load falls on all three alike.
struct PairTiming {
  double canyon_ms[2];   // wall, 1 and 2 threads
  double canyon_cpu_ms;  // CPU, 1 thread
  double pcl_voxel_grid_ms, pcl_align_ms, pcl_total_ms, pcl_cpu_ms;
  std::size_t canyon_points;
  Eigen::Isometry3d canyon_T_target_source;
  PclGicpStep pcl;  // the last step
};

PairTiming time_pair(const Pair& pair, const Eigen::Isometry3d& guess, int repeats) {
  OdometryParams params;
  params.method = "gicp";
  cpu::CpuBackend backends[2] = {cpu::CpuBackend(1), cpu::CpuBackend(2)};
  const FrameStep steps[2] = {FrameStep(backends[0], params), FrameStep(backends[1], params)};
  const std::unique_ptr<BackendTarget> targets[2] = {prepare_target(steps[0], pair.target),
                                                     prepare_target(steps[1], pair.target)};
  PclGicp pcl{PclGicpSettings{}};
  pcl.set_target(xyz_of(pair.target));
  const std::vector<float> source = xyz_of(pair.source);

  PairTiming out{};
  std::vector<double> canyon_ms[2], canyon_cpu, voxel, align, total, pcl_cpu;
  for (int r = 0; r < kWarmup + repeats; ++r) {
    const bool timed = r >= kWarmup;
    for (int b = 0; b < 2; ++b) {
      const double cpu_start = thread_cpu_ms();
      const TimedFrame s = run_frame_step(steps[b], *targets[b], pair.source, guess);
      if (timed && b == 0) canyon_cpu.push_back(thread_cpu_ms() - cpu_start);
      if (timed) canyon_ms[b].push_back(s.times.total);
      out.canyon_T_target_source = s.T_target_source;
    }
    const double cpu_start = thread_cpu_ms();
    out.pcl = pcl.step(source, to_row_major(guess));
    if (!timed) continue;
    pcl_cpu.push_back(thread_cpu_ms() - cpu_start);
    voxel.push_back(out.pcl.voxel_grid_ms);
    align.push_back(out.pcl.align_ms);
    total.push_back(out.pcl.total_ms);
  }
  for (int b = 0; b < 2; ++b) out.canyon_ms[b] = summarize(canyon_ms[b]).median;
  out.canyon_cpu_ms = summarize(canyon_cpu).median;
  out.pcl_voxel_grid_ms = summarize(voxel).median;
  out.pcl_align_ms = summarize(align).median;
  out.pcl_total_ms = summarize(total).median;
  out.pcl_cpu_ms = summarize(pcl_cpu).median;
  out.canyon_points = steps[0].run(pair.source, nullptr, Eigen::Isometry3d::Identity()).points;
  return out;
}


// NDT on the real pair from the identity: canyon's ndt and ndt-omp at 1 and 2 threads and PCL's NDT
// (single-threaded), taking turns frame by frame.
void time_ndt(const Pair& pair, int repeats) {
  PclNdt pcl{PclNdtSettings{}};
  pcl.set_target(xyz_of(pair.target));
  const std::vector<float> source = xyz_of(pair.source);
  const char* methods[2] = {"ndt", "ndt-omp"};
  cpu::CpuBackend backends[2] = {cpu::CpuBackend(1), cpu::CpuBackend(2)};
  std::vector<std::unique_ptr<FrameStep>> steps;
  std::vector<std::unique_ptr<BackendTarget>> targets;
  for (const char* m : methods) {
    for (auto& b : backends) {
      OdometryParams params;
      params.method = m;
      steps.push_back(std::make_unique<FrameStep>(b, params));
      targets.push_back(prepare_target(*steps.back(), pair.target));
    }
  }
  std::vector<std::vector<double>> ms(steps.size());
  std::vector<TimedFrame> last(steps.size());
  std::vector<double> pcl_total, pcl_align;
  PclNdtStep pcl_last;
  for (int r = 0; r < kWarmup + repeats; ++r) {
    for (std::size_t k = 0; k < steps.size(); ++k) {
      last[k] = run_frame_step(*steps[k], *targets[k], pair.source, Eigen::Isometry3d::Identity());
      if (r >= kWarmup) ms[k].push_back(last[k].times.total);
    }
    pcl_last = pcl.step(source, to_row_major(Eigen::Isometry3d::Identity()), true);
    if (r >= kWarmup) {
      pcl_total.push_back(pcl_last.total_ms);
      pcl_align.push_back(pcl_last.align_ms);
    }
  }
  const Eigen::Isometry3d pcl_pose = from_row_major(pcl_last.T_target_source);
  std::printf("\nNDT on the %s pair (resolution 1 m, step 0.1; PCL at epsilon 1e-4, since at its usual 0.01 it\n"
              "stops after one step): median ms per new frame over %d repeats, pose against PCL's\n\n",
              pair.name.c_str(), repeats);
  std::printf("%-22s %8s %8s %6s %8s %8s\n", "", "1 thread", "2 thr", "iters", "vs PCL cm", "deg");
  for (int m = 0; m < 2; ++m) {
    const test::PoseError e = test::pose_error(pcl_pose, last[2 * m].T_target_source);
    std::printf("canyon %-15s %8.2f %8.2f %6d %8.2f %8.3f\n", methods[m], summarize(ms[2 * m]).median,
                summarize(ms[2 * m + 1]).median, last[2 * m].iterations, 100 * e.translation, e.rotation_deg);
  }
  std::printf("pcl::NDT (align %.1f) %8.2f %8s %6d\n", summarize(pcl_align).median, summarize(pcl_total).median, "-",
              pcl_last.iterations);
  std::printf("PCL / canyon at 1 thread: ndt %.1fx, ndt-omp %.1fx\n", summarize(pcl_total).median / summarize(ms[0]).median,
              summarize(pcl_total).median / summarize(ms[2]).median);
}

std::vector<Pair> load_pairs(const std::filesystem::path& data) {
  std::vector<Pair> pairs;
  pairs.push_back({"real HDL-32E", read_scan(data / "fast_gicp_pair/251370668.pcd"),
                   read_scan(data / "fast_gicp_pair/251371071.pcd")});
  const Sequence kitti = open_sequence(data / "kitti_hdl64_seq8");
  for (std::size_t i = 1; i < kitti.scans.size(); ++i) {
    pairs.push_back({"kitti " + std::to_string(i - 1) + "->" + std::to_string(i), read_scan(kitti.scans[i - 1]),
                     read_scan(kitti.scans[i])});
  }
  return pairs;
}

int run(int argc, char** argv) {
  const std::filesystem::path data = data_root(argc, argv);
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const std::vector<Pair> pairs = load_pairs(data);
  std::printf(
      "canyon G-ICP and pcl::GeneralizedIterativeClosestPoint (PCL 1.13, single-threaded) on the same raw\n"
      "scans, median ms per new frame over %d repeats: wall, and the stepping thread's CPU time (less\n"
      "swayed by other processes than wall time). KITTI pairs start from canyon's motion of the pair before\n"
      "(constant velocity), the real pair from the identity. pcl - canyon: PCL's pose against canyon's;\n"
      "ok: PCL reports convergence.\n\n",
      repeats);
  std::printf("%-13s %13s | %20s %7s | %29s | %9s | %14s\n", "", "points", "canyon ms, 1 thread", "2 thr",
              "pcl ms, 1 thread", "pcl/canyon", "pcl - canyon");
  std::printf("%-13s %6s %6s | %10s %9s %7s | %6s %6s %7s %7s | %4s %4s | %5s %5s %3s\n", "pair", "canyon", "pcl",
              "wall", "cpu", "wall", "voxel", "align", "wall", "cpu", "wall", "cpu", "cm", "deg", "ok");
  Eigen::Isometry3d velocity = Eigen::Isometry3d::Identity();
  // canyon 1 thread wall and CPU, canyon 2 threads wall, PCL wall and CPU: sums over the KITTI pairs
  double kitti_ms[5] = {0, 0, 0, 0, 0};
  int kitti_pairs = 0;
  for (const Pair& pair : pairs) {
    const bool kitti = pair.name.rfind("kitti", 0) == 0;
    const Eigen::Isometry3d guess = kitti ? velocity : Eigen::Isometry3d::Identity();
    const PairTiming t = time_pair(pair, guess, repeats);
    const test::PoseError d = test::pose_error(t.canyon_T_target_source, from_row_major(t.pcl.T_target_source));
    if (kitti) {
      velocity = t.canyon_T_target_source;
      const double ms[5] = {t.canyon_ms[0], t.canyon_cpu_ms, t.canyon_ms[1], t.pcl_total_ms, t.pcl_cpu_ms};
      for (int i = 0; i < 5; ++i) kitti_ms[i] += ms[i];
      ++kitti_pairs;
    }
    std::printf("%-13s %6zu %6zu | %10.2f %9.2f %7.2f | %6.2f %6.1f %7.1f %7.1f | %3.1fx %3.1fx | %5.2f %5.3f %3s\n",
                pair.name.c_str(), t.canyon_points, t.pcl.points, t.canyon_ms[0], t.canyon_cpu_ms, t.canyon_ms[1],
                t.pcl_voxel_grid_ms, t.pcl_align_ms, t.pcl_total_ms, t.pcl_cpu_ms, t.pcl_total_ms / t.canyon_ms[0],
                t.pcl_cpu_ms / t.canyon_cpu_ms, 100.0 * d.translation, d.rotation_deg, t.pcl.converged ? "yes" : "no");
  }
  if (kitti_pairs > 0) {
    const auto fps = [&](int i) { return 1000.0 * kitti_pairs / kitti_ms[i]; };
    std::printf(
        "\nKITTI, mean over %d pairs, frames per second from wall (cpu) ms: canyon %.1f (%.1f) at 1 thread,"
        " %.1f at 2; PCL %.1f (%.1f)\n",
        kitti_pairs, fps(0), fps(1), fps(2), fps(3), fps(4));
  }
  time_ndt(pairs.front(), repeats);
  return 0;
}

}  // namespace
}  // namespace canyon::bench

int main(int argc, char** argv) {
  canyon::keep_freed_memory();
  try {
    return canyon::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pcl: %s\n", e.what());
    return 1;
  }
}
