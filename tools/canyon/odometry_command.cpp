// canyon odometry SEQ -o OUT: the main job. Runs the odometry over a sequence directory and writes the
// trajectory (KITTI and TUM), per-frame stage times and a summary; evaluates against ground truth when the
// sequence has it.
#include <cstdio>
#include <optional>

#include "core/io/sequence.hpp"
#include "core/odometry/run_outputs.hpp"
#include "tools/canyon/commands.hpp"
#include "tools/canyon/pipeline_options.hpp"
#include "tools/canyon/progress.hpp"

namespace canyon::cli {
namespace {

struct OdometryOptions {
  std::string sequence;
  std::string output;
  double period = 0.1;
  std::size_t max_frames = 0;
  PipelineOptions pipeline;
};

void print_table(const nlohmann::json& summary, const std::string& out) {
  std::printf("\n%-10s %8s %8s %8s %8s  (ms per frame)\n", "stage", "mean", "median", "p99", "max");
  for (const char* s : kStageNames) {
    const auto& t = summary["time_ms"][s];
    std::printf("%-10s %8.2f %8.2f %8.2f %8.2f\n", s, t["mean"].get<double>(), t["median"].get<double>(),
                t["p99"].get<double>(), t["max"].get<double>());
  }
  if (summary.contains("accuracy")) {
    const auto& a = summary["accuracy"];
    std::printf("\nagainst ground truth:\n");
    std::printf("  RPE translation (1 frame)  rmse %.4f m    mean %.4f m    max %.4f m\n",
                a["rpe_translation_m"]["rmse"].get<double>(), a["rpe_translation_m"]["mean"].get<double>(),
                a["rpe_translation_m"]["max"].get<double>());
    std::printf("  RPE rotation (1 frame)     rmse %.4f deg  mean %.4f deg  max %.4f deg\n",
                a["rpe_rotation_deg"]["rmse"].get<double>(), a["rpe_rotation_deg"]["mean"].get<double>(),
                a["rpe_rotation_deg"]["max"].get<double>());
    std::printf("  APE (%s aligned)%*s rmse %.4f m    max %.4f m\n", a["ape_alignment"].get<std::string>().c_str(),
                int(11 - a["ape_alignment"].get<std::string>().size()), "", a["ape_translation_m"]["rmse"].get<double>(),
                a["ape_translation_m"]["max"].get<double>());
  }
  std::printf("\n%zu frames, %.1f frames/s; outputs in %s (poses_kitti.txt, poses_tum.txt, frames.csv, "
              "summary.json)\n",
              summary["frames"].get<std::size_t>(), summary["frames_per_second"].get<double>(), out.c_str());
}

int run(const OdometryOptions& o) {
  const OdometryParams params = resolve_params(o.pipeline);
  const Sequence sequence = open_sequence(o.sequence, o.period);
  auto backend = make_backend(o.pipeline);
  const std::size_t n = o.max_frames && o.max_frames < sequence.scans.size() ? o.max_frames : sequence.scans.size();
  std::fprintf(stderr, "canyon odometry: %zu scans of %s, method %s, backend %s\n", n, o.sequence.c_str(),
               params.method.c_str(), backend->name().c_str());
  Progress progress("odometry", n);
  const SequenceRun result = run_sequence(
      sequence, *backend, params, [&](std::size_t done, std::size_t) { progress.update(done); }, n);
  progress.finish();

  std::optional<AccuracyReport> accuracy;
  if (sequence.ground_truth && sequence.ground_truth->size() >= result.trajectory.size()) {
    Trajectory gt;
    for (std::size_t i = 0; i < result.trajectory.size(); ++i)
      gt.push_back(sequence.ground_truth->stamps[i], sequence.ground_truth->poses[i]);
    accuracy = evaluate_accuracy(gt, result.trajectory);
  }
  RunDescription d{o.sequence, backend->name(), o.pipeline.threads, params};
  write_run_outputs(o.output, d, result, accuracy);
  print_table(make_summary(d, result, accuracy), o.output);
  return 0;
}

}  // namespace

Command add_odometry_command(CLI::App& app) {
  auto o = std::make_shared<OdometryOptions>();
  CLI::App* sub = app.add_subcommand("odometry", "run LiDAR odometry over a sequence directory");
  sub->add_option("sequence", o->sequence, "directory of scans (.pcd, .ply or KITTI .bin)")->required();
  sub->add_option("-o,--output", o->output, "output directory")->required();
  sub->add_option("--period", o->period, "seconds between scans when neither times.txt nor file names give stamps")
      ->capture_default_str();
  sub->add_option("--max-frames", o->max_frames, "stop after this many frames (0: all)")
      ->check(count_validator());
  add_pipeline_options(*sub, o->pipeline);
  return [o] { return run(*o); };
}

}  // namespace canyon::cli
