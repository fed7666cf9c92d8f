#pragma once
// One run of the plan: the odometry over a sequence, leaving in its directory the very files
// `canyon odometry` leaves (core/odometry/run_outputs.hpp), or failed.json when the run throws.
#include <filesystem>

#include "core/odometry/params.hpp"
#include "core/odometry/run_sequence.hpp"
#include "tools/bench/bench_plan.hpp"

namespace canyon::bench {

struct JobSettings {
  // Each job starts from its method's defaults (defaults_for), then this config file's keys, when given; the
  // method is the job's.
  std::filesystem::path config;
  int threads = 0;        // <= 0: OpenMP's default
  int device = 0;         // the GPU of the cuda runs
  std::size_t max_frames = 0;
};

// The frames the job will run.
std::size_t job_frames(const BenchPlan& plan, const BenchJob& job, const JobSettings& settings);

// Returns false, after writing failed.json, when the run failed; the message is in `error`.
bool run_job(const BenchPlan& plan, const BenchJob& job, const std::filesystem::path& report_dir,
             const JobSettings& settings, const ProgressFn& progress, std::string& error);

}  // namespace canyon::bench
