// Basin of convergence: on the synthetic street of tests/support, every registered method registers a frame
// to the one about a metre behind it from the truth perturbed by a given start error (a translation in a
// random direction, a rotation about a random axis, or both), with the odometry's default parameters.
// A trial succeeds when the result lies within 5 cm and 0.5 degrees of the truth. Every method sees the same
// scans and the same starts. Needs no data.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/odometry/frame_step.hpp"
#include "core/registration/methods.hpp"
#include "core/registration/solver.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon::bench {
namespace {

constexpr double kSuccessTranslation = 0.05;  // m
constexpr double kSuccessRotationDeg = 0.5;
constexpr double kRangeNoise = 0.02;  // m, as a real sensor's

// The truth and the two sweeps of one frame pair.
struct ScanPair {
  PointCloud target, source;
  Eigen::Isometry3d truth;  // T_target_source
};

// Poses along the street with a frame's worth of car motion between target and source, swept by an
// HDL-64E-like pattern (the tests' choice: 32 rings sample the ground too differently between sweeps).
std::vector<ScanPair> make_pairs(int count) {
  const test::SyntheticScene scene = test::make_street_scene(7);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  test::SweepParams sweep;
  sweep.rings = 64;
  sweep.min_elevation_deg = -24.8;
  sweep.max_elevation_deg = 2.0;
  sweep.columns = 3600;
  sweep.range_noise = kRangeNoise;
  std::vector<ScanPair> pairs;
  for (int i = 0; i < count; ++i) {
    Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
    T_world_target.translation() = Eigen::Vector3d(-60.0 + 120.0 * u(rng), 0.5 * (u(rng) - 0.5), 1.8);
    T_world_target.linear() = Eigen::AngleAxisd(0.2 * (u(rng) - 0.5), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.translation() = Eigen::Vector3d(0.8 + 0.4 * u(rng), 0.2 * (u(rng) - 0.5), 0.05 * (u(rng) - 0.5));
    motion.linear() = Eigen::AngleAxisd(0.04 * (u(rng) - 0.5), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    sweep.seed = 100 + i;
    ScanPair p{test::scan_scene(scene, T_world_target, sweep), {}, motion};
    sweep.seed = 200 + i;
    p.source = test::scan_scene(scene, T_world_target * motion, sweep);
    pairs.push_back(std::move(p));
  }
  return pairs;
}

struct StartError {
  double meters, degrees;
};

struct StartErrorSeries {
  std::string title;
  std::vector<StartError> starts;
};

std::vector<StartErrorSeries> start_error_series() {
  StartErrorSeries translation{"translation only (m)", {}}, rotation{"rotation only (deg)", {}},
      both{"translation and rotation (m / deg); 0: from the truth, the method's own bias", {{0.0, 0.0}}};
  for (int i = 1; i <= 8; ++i) {
    translation.starts.push_back({0.25 * i, 0.0});
    rotation.starts.push_back({0.0, 2.5 * i});
    both.starts.push_back({0.25 * i, 2.5 * i});
  }
  return {translation, rotation, both};
}

// One method's targets and sources for every pair, prepared once for all its trials.
struct PreparedPairs {
  RegistrationParams registration;
  std::vector<std::unique_ptr<BackendTarget>> targets;
  std::vector<std::unique_ptr<BackendCloud>> sources;
};

PreparedPairs prepare_pairs(Backend& backend, const std::string& method, const std::vector<ScanPair>& pairs) {
  OdometryParams params;
  params.method = method;
  const FrameStep step(backend, params);
  PreparedPairs out;
  out.registration = step.registration();
  for (const ScanPair& p : pairs) {
    out.targets.push_back(step.target(*step.run(p.target, nullptr, Eigen::Isometry3d::Identity()).cloud));
    out.sources.push_back(step.run(p.source, nullptr, Eigen::Isometry3d::Identity()).cloud);
  }
  return out;
}

// Success rate per start error of `series`. Trial t uses pair t mod pairs and a start drawn from a seed of
// (series, start, trial) alone, so that every method is given the same ones.
std::vector<double> success_rates(Backend& backend, const PreparedPairs& prepared, const std::vector<ScanPair>& pairs,
                                  const StartErrorSeries& series, int series_index, int trials) {
  std::vector<double> rates;
  for (std::size_t s = 0; s < series.starts.size(); ++s) {
    int successes = 0;
    for (int t = 0; t < trials; ++t) {
      std::mt19937 rng(uint32_t(1000000 * series_index + 1000 * s + t));
      const std::size_t k = std::size_t(t) % pairs.size();
      const Eigen::Isometry3d guess =
          pairs[k].truth * test::random_perturbation(rng, series.starts[s].meters, series.starts[s].degrees);
      const RegistrationResult r =
          align(backend, *prepared.targets[k], *prepared.sources[k], guess, prepared.registration);
      const test::PoseError e = test::pose_error(pairs[k].truth, r.T_target_source);
      if (e.translation < kSuccessTranslation && e.rotation_deg < kSuccessRotationDeg) ++successes;
    }
    rates.push_back(100.0 * successes / trials);
  }
  return rates;
}

std::string start_label(const StartError& s) {
  char buf[32];
  if (s.degrees == 0.0 && s.meters == 0.0) {
    std::snprintf(buf, sizeof buf, "0");
  } else if (s.degrees == 0.0) {
    std::snprintf(buf, sizeof buf, "%.2f", s.meters);
  } else if (s.meters == 0.0) {
    std::snprintf(buf, sizeof buf, "%.1f", s.degrees);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f/%.1f", s.meters, s.degrees);
  }
  return buf;
}

}  // namespace
}  // namespace canyon::bench

int main(int argc, char** argv) {
  using namespace canyon;
  using namespace canyon::bench;
  CLI::App app{"bench_basin: success rate of every registered method against the start error, synthetic street"};
  int trials = 20, threads = 2, pair_count = 4;
  std::vector<std::string> methods;
  app.add_option("--trials", trials, "trials per method and start error")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "CPU backend threads")->check(CLI::PositiveNumber);
  app.add_option("--pairs", pair_count, "synthetic frame pairs the trials cycle through")->check(CLI::PositiveNumber);
  app.add_option("--method", methods, "only these methods (default: every registered one)");
  CLI11_PARSE(app, argc, argv);
  try {
    for (const std::string& m : methods) find_method(m);
    if (methods.empty()) {
      for (const Method& m : registered_methods()) {
        if (is_point_wise(m)) methods.push_back(m.name);
      }
    }
    const std::vector<ScanPair> pairs = make_pairs(pair_count);
    cpu::CpuBackend backend(threads);
    std::vector<PreparedPairs> prepared;
    for (const std::string& m : methods) prepared.push_back(prepare_pairs(backend, m, pairs));
    std::printf(
        "basin of convergence on the synthetic street: %d pairs (HDL-64E-like, %.0f cm range noise),\n"
        "%d trials per cell, %d threads; %% of trials ending within %.0f cm and %.1f deg of the truth\n",
        pair_count, 100 * kRangeNoise, trials, threads, 100 * kSuccessTranslation, kSuccessRotationDeg);
    const std::vector<StartErrorSeries> all_series = start_error_series();
    for (std::size_t w = 0; w < all_series.size(); ++w) {
      std::printf("\nstart error: %s\n%-7s", all_series[w].title.c_str(), "method");
      for (const StartError& s : all_series[w].starts) std::printf(" %9s", start_label(s).c_str());
      std::printf("\n");
      for (std::size_t m = 0; m < methods.size(); ++m) {
        std::printf("%-7s", methods[m].c_str());
        for (double rate : success_rates(backend, prepared[m], pairs, all_series[w], int(w), trials)) {
          std::printf(" %8.0f%%", rate);
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_basin: %s\n", e.what());
    return 1;
  }
  return 0;
}
