#include "tools/bench/run_job.hpp"

#include "core/odometry/run_outputs.hpp"
#include "tools/bench/run_files.hpp"
#include "tools/backends/backend_factory.hpp"

namespace canyon::bench {

std::size_t job_frames(const BenchPlan& plan, const BenchJob& job, const JobSettings& settings) {
  const std::size_t scans = plan.sequences[job.sequence].sequence.size();
  return settings.max_frames > 0 && settings.max_frames < scans ? settings.max_frames : scans;
}

bool run_job(const BenchPlan& plan, const BenchJob& job, const std::filesystem::path& report_dir,
             const JobSettings& settings, const ProgressFn& progress, std::string& error) {
  const Sequence& sequence = plan.sequences[job.sequence].sequence;
  const std::filesystem::path dir = report_dir / job.dir;
  std::filesystem::remove(dir / "summary.json");
  std::filesystem::remove(dir / kFailedRunFile);
  try {
    OdometryParams params = defaults_for(job.method);
    if (!settings.config.empty()) update_from_file(params, settings.config);
    params.method = job.method;
    validate(params);
    auto backend = make_backend(parse_backend_kind(job.backend), settings.threads, settings.device);
    RunOptions options;
    options.max_frames = job_frames(plan, job, settings);
    // The report pairs a run's poses with the ground truth by position, which a skipped scan would shift.
    options.strict = true;
    options.progress = progress;
    const SequenceRun run = run_sequence(sequence, *backend, params, options);
    const RunDescription description{sequence.root.string(), backend->name(), settings.threads, params};
    write_run_outputs(dir, description, run, evaluate_run_accuracy(sequence, run));
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    write_failed_run(dir, {{"sequence", sequence.root.string()}, {"method", job.method}, {"backend", job.backend}},
                     error);
    return false;
  }
}

}  // namespace canyon::bench
