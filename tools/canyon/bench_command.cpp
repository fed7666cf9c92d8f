// canyon bench: the benchmark paper's experiment as one command (issue 5). Every chosen method on every
// sequence and available backend, then the report: tables, summary.json and figures.
//   canyon bench --methods LIST|all --backends cpu,cuda --sequences SEQ... -o REPORT
//   canyon bench report RUN... -o REPORT   the report alone, from run directories (the workflow's last rule)
//   canyon bench plan --sequences SEQ...   the runs as JSON, for the workflow
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "core/types/error.hpp"
#include "tools/bench/bench_plan.hpp"
#include "tools/bench/report.hpp"
#include "tools/bench/run_job.hpp"
#include "tools/canyon/commands.hpp"
#include "tools/canyon/pipeline_options.hpp"
#include "tools/canyon/progress.hpp"
#include "tools/canyon/recording_options.hpp"

namespace canyon::cli {
namespace {

struct BenchOptions {
  bench::PlanRequest plan;
  std::string output, config;
  int threads = 0;
  int device = 0;
  std::size_t max_frames = 0;
  double delta_meters = 0.0;
  bool no_figures = false;
  std::vector<std::string> runs;  // bench report
};

bench::ReportOptions report_options(const BenchOptions& o, std::vector<std::filesystem::path> runs) {
  bench::ReportOptions r;
  r.runs = std::move(runs);
  r.output = o.output;
  r.evaluation.delta_meters = o.delta_meters;
  r.figures = !o.no_figures;
  return r;
}

void report(const bench::ReportOptions& options) {
  bench::write_report(options, [](std::size_t done, std::size_t total, const std::filesystem::path& dir) {
    std::fprintf(stderr, "bench report: %zu/%zu runs evaluated (%s)\n", done, total, dir.string().c_str());
  });
  std::fprintf(stderr, "bench report: %s/tables.md, accuracy.csv, timing.csv, summary.json%s\n",
               options.output.string().c_str(), options.figures ? ", figures/" : "");
}

void print_skipped(const bench::BenchPlan& plan) {
  for (const auto& s : plan.skipped)
    std::fprintf(stderr, "canyon bench: notice: skipping backend %s: %s\n", s.backend.c_str(), s.reason.c_str());
}

// Progress per job on its own line, and the whole matrix after each job.
int run_bench(const BenchOptions& o) {
  if (o.output.empty()) throw InputError("canyon bench: -o REPORT is required");
  const bench::BenchPlan plan = bench::make_plan(o.plan);
  print_skipped(plan);
  bench::JobSettings settings;
  settings.config = o.config;
  // A bad config stops the bench before the first job rather than failing every one.
  if (!o.config.empty()) {
    OdometryParams checked;
    update_from_file(checked, o.config);
  }
  settings.threads = o.threads;
  settings.device = o.device;
  settings.max_frames = o.max_frames;

  std::size_t total_frames = 0, frames_done = 0;
  for (const auto& job : plan.jobs) total_frames += bench::job_frames(plan, job, settings);
  std::fprintf(stderr, "canyon bench: %zu runs (%zu methods x %zu backends x %zu sequences), %zu frames\n",
               plan.jobs.size(), plan.methods.size(), plan.backends.size(), plan.sequences.size(), total_frames);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::filesystem::path> runs;
  std::size_t failed = 0;
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
    const bench::BenchJob& job = plan.jobs[j];
    const std::size_t n = bench::job_frames(plan, job, settings);
    Progress progress("[" + std::to_string(j + 1) + "/" + std::to_string(plan.jobs.size()) + "] " + job.method + "/" +
                          job.backend + " on " + plan.sequences[job.sequence].label,
                      n);
    std::string error;
    if (!bench::run_job(
            plan, job, o.output, settings, [&](std::size_t done, std::size_t) { progress.update(done); }, error)) {
      ++failed;
      std::fprintf(stderr, "\ncanyon bench: run %s failed: %s\n", job.dir.string().c_str(), error.c_str());
    }
    progress.finish();
    runs.push_back(std::filesystem::path(o.output) / job.dir);
    frames_done += n;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = frames_done ? elapsed * double(total_frames - frames_done) / double(frames_done) : 0.0;
    std::fprintf(stderr, "canyon bench: %zu/%zu runs, %zu/%zu frames, %.0f s elapsed, about %.0f s left\n", j + 1,
                 plan.jobs.size(), frames_done, total_frames, elapsed, left);
  }
  report(report_options(o, runs));
  if (failed) std::fprintf(stderr, "canyon bench: %zu of %zu runs failed (see the report)\n", failed, plan.jobs.size());
  return failed ? 1 : 0;
}

int run_report(const BenchOptions& o) {
  report(report_options(o, {o.runs.begin(), o.runs.end()}));
  return 0;
}

int run_plan(const BenchOptions& o) {
  const bench::BenchPlan plan = bench::make_plan(o.plan);
  print_skipped(plan);
  std::cout << bench::to_json(plan).dump(2) << "\n";
  return 0;
}

void add_matrix_options(CLI::App& app, BenchOptions& o) {
  app.add_option("--methods", o.plan.methods, "methods of the registry, comma-separated, or all")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--backends", o.plan.backends, "cpu and/or cuda, comma-separated; unavailable ones are skipped")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--sequences", o.plan.sequences, "sequence directories or recordings (bags, pcaps)")->expected(1, -1);
  app.add_option("--period", o.plan.period, "seconds between scans when neither times.txt nor file names give stamps")
      ->capture_default_str();
  add_recording_options(app, o.plan.recording);
}

void add_report_options(CLI::App& app, BenchOptions& o) {
  app.add_option("-o,--output", o.output, "report directory");
  // CLI11's NonNegativeNumber names its range up to DBL_MAX in all 309 digits: say it in words instead.
  const CLI::Validator metres(
      [](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(v) && v >= 0.0;
        return ok ? std::string() : "must be a finite number of metres, 0 or more, not '" + text + "'";
      },
      "METRES");
  app.add_option("--delta-meters", o.delta_meters, "also RPE over pose pairs this many metres of path apart")
      ->check(metres);
  app.add_flag("--no-figures", o.no_figures, "tables and summary.json only (no Python needed)");
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "run every method on every sequence and backend; tables and figures");
  add_matrix_options(*sub, *o);
  add_report_options(*sub, *o);
  add_threads_option(*sub, o->threads, "CPU threads per run (default: OMP_NUM_THREADS or all cores)");
  add_device_option(*sub, o->device);
  sub->add_option("--max-frames", o->max_frames, "stop each run after this many frames (0: all)")
      ->check(count_validator());
  sub->add_option("--config", o->config, "JSON parameter file for every run (e.g. a run's summary.json parameters)");

  CLI::App* report_cmd =
      sub->add_subcommand("report", "the report alone, from run directories (runs/SEQ/METHOD/BACKEND)");
  report_cmd->add_option("runs", o->runs, "run directories written by canyon bench or canyon odometry")->required();
  add_report_options(*report_cmd, *o);
  report_cmd->get_option("-o")->required();

  CLI::App* plan_cmd = sub->add_subcommand("plan", "print the runs a bench would make, as JSON (for the workflow)");
  add_matrix_options(*plan_cmd, *o);
  plan_cmd->add_flag("--assume-available", o->plan.assume_available,
                     "keep backends this machine lacks (a cluster's nodes may have them)");

  return [o, report_cmd, plan_cmd] {
    if (report_cmd->parsed()) return run_report(*o);
    if (plan_cmd->parsed()) return run_plan(*o);
    return run_bench(*o);
  };
}

}  // namespace canyon::cli
