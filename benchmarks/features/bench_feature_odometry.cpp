// Per-stage times of the feature-wise methods at 2 threads, beside G-ICP on the same frames:
//   the real HDL-32E pair (../shared/data/fast_gicp_pair), registered 20 times (the second frame's stages);
//   and, given as a second argument, a sequence (e.g. `canyon simulate --preset canyon --frames 300`).
// The budgets: extraction + scan-to-scan odometry (preprocess + features + optimize) <= 5 ms,
// mapping <= 15 ms a frame. Usage: bench_feature_odometry [DATA_DIR] [SEQUENCE_DIR]
#include <cstdio>
#include <string>
#include <vector>

#include "benchmarks/registration/data_root.hpp"
#include "tools/canyon/steady_heap.hpp"
#include "core/eval/statistics.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/odometry/odometry.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"

namespace canyon {
namespace {

constexpr int kThreads = 2;
constexpr int kPairRepeats = 20;

struct StageSamples {
  std::vector<double> front, mapping, total;  // front: preprocess + features + optimize
};

void add(StageSamples& s, const FrameResult& r) {
  s.front.push_back(r.times.preprocess + r.times.features + r.times.optimize);
  s.mapping.push_back(r.times.mapping);
  s.total.push_back(r.times.total);
}

void print_row(const std::string& what, const std::string& method, const char* stage, const std::vector<double>& v) {
  std::printf("| %s | %s | %s | %.2f | %.2f | %.2f | %.2f |\n", what.c_str(), method.c_str(), stage, eval::mean(v),
              eval::median(v), eval::percentile(v, 99.0), eval::max(v));
}

void print(const std::string& what, const std::string& method, const StageSamples& s) {
  print_row(what, method, "extraction + odometry", s.front);
  print_row(what, method, "mapping", s.mapping);
  print_row(what, method, "total", s.total);
}

std::vector<std::string> methods() {
  std::vector<std::string> out;
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m)) out.push_back(m.name);
  }
  out.push_back("gicp");  // the point-wise reference on the same frames
  return out;
}

StageSamples run_pair(const std::string& method, const PointCloud& a, const PointCloud& b) {
  cpu::CpuBackend backend(kThreads);
  OdometryParams params;
  params.method = method;
  StageSamples s;
  for (int k = 0; k < kPairRepeats; ++k) {
    Odometry odometry(backend, params);
    odometry.add_frame(a, 0.0);
    add(s, odometry.add_frame(b, 1.0));  // a second later, as canyon register stamps it: every variant maps it
  }
  return s;
}

StageSamples run_sequence(const std::string& method, const Sequence& seq) {
  cpu::CpuBackend backend(kThreads);
  OdometryParams params;
  params.method = method;
  Odometry odometry(backend, params);
  StageSamples s;
  for (std::size_t k = 0; k < seq.size(); ++k) add(s, odometry.add_frame(seq.read(k), seq.stamps[k]));
  return s;
}

}  // namespace
}  // namespace canyon

int main(int argc, char** argv) {
  using namespace canyon;
  keep_freed_memory();  // as bench_kitti and bench_pcl: a frame's time must not depend on heap history
  try {
    std::printf("# feature-wise stages, cpu backend, %d threads (ms per frame)\n\n", kThreads);
    std::printf("| data | method | stage | mean | median | p99 | max |\n|---|---|---|---:|---:|---:|---:|\n");
    const auto pair = bench::data_root(argc, argv) / "fast_gicp_pair";
    if (std::filesystem::exists(pair)) {
      const PointCloud a = read_scan(pair / "251370668.pcd"), b = read_scan(pair / "251371071.pcd");
      for (const std::string& m : methods()) print("HDL-32E pair", m, run_pair(m, a, b));
    } else {
      std::printf("(no %s: the real pair is skipped)\n", pair.c_str());
    }
    if (argc > 2) {
      const Sequence seq = open_sequence(argv[2]);
      const std::string name = std::filesystem::path(argv[2]).filename().string();
      for (const std::string& m : methods()) print(name, m, run_sequence(m, seq));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_feature_odometry: %s\n", e.what());
    return 1;
  }
  return 0;
}
