// The CUDA backend on real and simulated scans, beside the CPU backend on the same host:
//   - per-stage device time of a frame (CUDA events around each backend call),
//   - frame latency p50 / p99 / max, raw scan uploaded to pose on the host,
//   - throughput of several pipelines at once (one backend per thread) on one GPU.
// Settings are the odometry defaults (small_gicp's benchmark: leaf 0.25 m, k = 10, VGICP voxel 1 m,
// max correspondence 1 m). Frames are played back and forth so each is registered to a neighbour.
// Usage: bench_cuda [DATA_DIR] [--frames N] [--cpu-frames N] [--methods a,b] [--out FILE]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "benchmarks/cuda/frame_pipeline.hpp"
#include "core/io/scan_io.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "cuda/cuda_backend.hpp"
#if CANYON_BENCH_SYNTHETIC_DRIVE
#include "tests/support/synthetic_scene.hpp"
#endif

using namespace canyon;

namespace {

struct Dataset {
  std::string name;
  std::vector<PointCloud> scans;
};

// 0, 1, ..., n-1, n-2, ..., 1, 0, 1, ...: every frame follows a neighbour.
std::size_t ping_pong(std::size_t frame, std::size_t n) {
  if (n < 2) return 0;
  const std::size_t period = 2 * (n - 1);
  const std::size_t i = frame % period;
  return i < n ? i : period - i;
}

struct Stats {
  double p50 = 0, p99 = 0, max = 0, mean = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))]; };
  s.p50 = at(0.5);
  s.p99 = at(0.99);
  s.max = v.back();
  for (double x : v) s.mean += x / double(v.size());
  return s;
}

class Report {
 public:
  void line(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
    char buf[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof(buf), fmt, args);
    va_end(args);
    std::printf("%s\n", buf);
    std::fflush(stdout);
    text_ += buf;
    text_ += '\n';
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

OdometryParams params_for(const std::string& method) { return defaults_for(method); }

struct LatencyRun {
  Stats latency;
  double iterations = 0;
};

LatencyRun run_latency(Backend& backend, const Dataset& d, const std::string& method, int frames) {
  bench::FramePipeline pipeline(backend, params_for(method));
  const int warmup = 5;
  std::vector<double> ms;
  double iterations = 0;
  for (int f = 0; f < frames + warmup; ++f) {
    const bench::FrameResult r = pipeline.add(d.scans[ping_pong(std::size_t(f), d.scans.size())]);
    if (f < warmup) continue;
    ms.push_back(r.milliseconds);
    iterations += r.iterations;
  }
  return {stats(ms), iterations / frames};
}

// Device milliseconds per frame by stage, and linearize calls per frame.
std::map<std::string, double> run_stage_times(cuda::CudaBackend& gpu, const Dataset& d, const std::string& method,
                                              int frames, double* linearize_calls) {
  bench::FramePipeline pipeline(gpu, params_for(method));
  pipeline.add(d.scans[0]);
  gpu.set_stage_timing(true);
  gpu.take_stage_times();
  std::map<std::string, double> sum;
  int calls = 0;
  for (int f = 1; f <= frames; ++f) {
    pipeline.add(d.scans[ping_pong(std::size_t(f), d.scans.size())]);
    for (const cuda::StageTime& s : gpu.take_stage_times()) {
      sum[s.stage] += s.milliseconds / frames;
      calls += s.stage == "linearize" ? 1 : 0;
    }
  }
  gpu.set_stage_timing(false);
  *linearize_calls = double(calls) / frames;
  return sum;
}

// `pipelines` threads, each with its own backend and pipeline, `frames` frames each.
std::pair<double, Stats> run_throughput(const Dataset& d, const std::string& method, int pipelines, int frames) {
  std::vector<std::unique_ptr<cuda::CudaBackend>> backends;
  for (int p = 0; p < pipelines; ++p) backends.push_back(std::make_unique<cuda::CudaBackend>(0, 0));
  std::vector<std::vector<double>> ms(pipelines);
  std::vector<std::thread> threads;
  std::vector<std::string> errors(pipelines);
  const auto start = std::chrono::steady_clock::now();
  for (int p = 0; p < pipelines; ++p) {
    threads.emplace_back([&, p] {
      try {
        bench::FramePipeline pipeline(*backends[p], params_for(method));
        for (int f = 0; f < frames; ++f) {
          ms[p].push_back(pipeline.add(d.scans[ping_pong(std::size_t(f + p), d.scans.size())]).milliseconds);
        }
      } catch (const std::exception& e) {
        errors[p] = e.what();
      }
    });
  }
  for (auto& t : threads) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& e : errors) {
    if (!e.empty()) throw std::runtime_error(e);
  }
  std::vector<double> all;
  for (const auto& v : ms) all.insert(all.end(), v.begin() + std::min<std::size_t>(v.size(), 3), v.end());
  return {double(pipelines) * frames / seconds, stats(all)};
}

std::vector<Dataset> load_datasets(const std::filesystem::path& data) {
  std::vector<Dataset> sets;
  if (std::filesystem::exists(data / "fast_gicp_pair")) {
    sets.push_back({"HDL-32E pair", {read_scan(data / "fast_gicp_pair/251370668.pcd"),
                                     read_scan(data / "fast_gicp_pair/251371071.pcd")}});
  }
  if (std::filesystem::exists(data / "kitti_hdl64_seq8/velodyne")) {
    Dataset kitti{"KITTI HDL-64E", {}};
    for (int i = 0; i < 8; ++i) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06d.bin", i);
      kitti.scans.push_back(read_scan(data / "kitti_hdl64_seq8/velodyne" / name));
    }
    sets.push_back(std::move(kitti));
  }
#if CANYON_BENCH_SYNTHETIC_DRIVE
  Dataset drive{"simulated HDL-32E drive", {}};
  const test::SyntheticScene scene = test::make_street_scene(21);
  test::SweepParams sweep;
  sweep.range_noise = 0.01;
  for (int i = 0; i < 20; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(1.0 * i - 10.0, 0.3 * std::sin(0.2 * i), 1.8);
    T.linear() = Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    sweep.seed = uint32_t(i + 1);
    drive.scans.push_back(test::scan_scene(scene, T, sweep));
  }
  sets.push_back(std::move(drive));
#endif
  return sets;
}

double mean_points(const Dataset& d) {
  double n = 0;
  for (const auto& s : d.scans) n += double(s.size()) / double(d.scans.size());
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("CANYON_DATA");
  std::filesystem::path data = env ? env : "../shared/data";
  int frames = 300, cpu_frames = 40;
  std::string out_path, only_methods;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else if (a == "--cpu-frames" && i + 1 < argc) {
      cpu_frames = std::atoi(argv[++i]);
    } else if (a == "--methods" && i + 1 < argc) {
      only_methods = "," + std::string(argv[++i]) + ",";
    } else if (a == "--out" && i + 1 < argc) {
      out_path = argv[++i];
    } else {
      data = a;
    }
  }
  std::string why;
  if (!cuda::device_available(&why)) {
    std::fprintf(stderr, "bench_cuda: %s\n", why.c_str());
    return 1;
  }
  try {
    const std::vector<Dataset> sets = load_datasets(data);
    cuda::CudaBackend gpu(0, 0);
    cpu::CpuBackend cpu;
    Report report;
    report.line("# canyon CUDA backend: %s; CPU backend on %d OpenMP threads (%u hardware threads)",
                gpu.device_name().c_str(), cpu.threads(), std::thread::hardware_concurrency());
    report.line("frames: %d per GPU row, %d per CPU row; ms from raw scan in to pose out", frames, cpu_frames);
    report.line("");
    report.line("## Frame latency (ms)");
    report.line("| data | raw points | method | backend | p50 | p99 | max | mean | iterations |");
    report.line("|---|---|---|---|---|---|---|---|---|");
    std::vector<std::string> methods;
    for (const Method& m : registered_methods()) {
      const bool chosen = only_methods.empty() || only_methods.find("," + m.name + ",") != std::string::npos;
      if (runs_on(m, "cuda") && chosen) methods.push_back(m.name);
    }
    for (const Dataset& d : sets) {
      for (const std::string& name : methods) {
        const char* method = name.c_str();
        const LatencyRun g = run_latency(gpu, d, method, frames);
        const LatencyRun c = run_latency(cpu, d, method, cpu_frames);
        for (const auto& [name, r] : {std::pair{"cuda", g}, std::pair{"cpu", c}}) {
          report.line("| %s | %.0f | %s | %s | %.3f | %.3f | %.3f | %.3f | %.1f |", d.name.c_str(), mean_points(d),
                      method, name, r.latency.p50, r.latency.p99, r.latency.max, r.latency.mean, r.iterations);
        }
        report.line("| | | | speed-up (p50) | %.1fx | | | | |", c.latency.p50 / g.latency.p50);
      }
    }
    report.line("");
    report.line("## GPU device time per frame by stage (ms, CUDA events)");
    report.line("| data | method | upload | downsample | covariances | build_target | linearize | linearize calls |");
    report.line("|---|---|---|---|---|---|---|---|");
    for (const Dataset& d : sets) {
      for (const std::string& name : methods) {
        const char* method = name.c_str();
        double calls = 0;
        auto t = run_stage_times(gpu, d, method, std::min(frames, 100), &calls);
        report.line("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.1f |", d.name.c_str(), method, t["upload"],
                    t["downsample"], t["covariances"], t["build_target"], t["linearize"], calls);
      }
    }
    report.line("");
    report.line("## Throughput, several pipelines on one GPU (vgicp, one backend per thread)");
    report.line("| data | pipelines | frames/s | frame p50 ms | frame p99 ms |");
    report.line("|---|---|---|---|---|");
    for (const Dataset& d : sets) {
      for (int p : {1, 2, 4, 8, 16}) {
        const auto [fps, s] = run_throughput(d, "vgicp", p, std::max(20, frames / 2));
        report.line("| %s | %d | %.0f | %.3f | %.3f |", d.name.c_str(), p, fps, s.p50, s.p99);
      }
    }
    if (!out_path.empty()) std::ofstream(out_path) << report.text();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_cuda: %s\n", e.what());
    return 1;
  }
  return 0;
}
