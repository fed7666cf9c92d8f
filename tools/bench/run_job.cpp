#include "tools/bench/run_job.hpp"

#include <optional>

#include "core/odometry/run_outputs.hpp"
#include "tools/bench/run_files.hpp"
#include "tools/backends/backend_factory.hpp"

namespace canyon::bench {
namespace {

// The ground truth of the frames run, as `canyon odometry` evaluates it.
std::optional<AccuracyReport> accuracy_of(const Sequence& sequence, const Trajectory& estimate) {
  if (!sequence.ground_truth || sequence.ground_truth->size() < estimate.size()) return std::nullopt;
  Trajectory gt;
  for (std::size_t i = 0; i < estimate.size(); ++i)
    gt.push_back(sequence.ground_truth->stamps[i], sequence.ground_truth->poses[i]);
  return evaluate_accuracy(gt, estimate);
}

}  // namespace

std::size_t job_frames(const BenchPlan& plan, const BenchJob& job, const JobSettings& settings) {
  const std::size_t scans = plan.sequences[job.sequence].sequence.scans.size();
  return settings.max_frames > 0 && settings.max_frames < scans ? settings.max_frames : scans;
}

bool run_job(const BenchPlan& plan, const BenchJob& job, const std::filesystem::path& report_dir,
             const JobSettings& settings, const ProgressFn& progress, std::string& error) {
  const Sequence& sequence = plan.sequences[job.sequence].sequence;
  const std::filesystem::path dir = report_dir / job.dir;
  std::filesystem::remove(dir / "summary.json");
  std::filesystem::remove(dir / kFailedRunFile);
  OdometryParams params = settings.params;
  params.method = job.method;
  try {
    validate(params);
    auto backend = make_backend(parse_backend_kind(job.backend), settings.threads);
    const SequenceRun run = run_sequence(sequence, *backend, params, progress, job_frames(plan, job, settings));
    const RunDescription description{sequence.root.string(), backend->name(), settings.threads, params};
    write_run_outputs(dir, description, run, accuracy_of(sequence, run.trajectory));
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    write_failed_run(dir, {{"sequence", sequence.root.string()}, {"method", job.method}, {"backend", job.backend}},
                     error);
    return false;
  }
}

}  // namespace canyon::bench
