// canyon odometry SEQ -o OUT: the main job. Runs the odometry over a sequence directory and writes the
// trajectory (KITTI and TUM) and per-frame stage times as it goes, then a summary; evaluates against ground
// truth when the sequence has it.
#include <cstdio>

#include "core/io/sequence.hpp"
#include "core/odometry/run_outputs.hpp"
#include "tools/canyon/commands.hpp"
#include "tools/canyon/pipeline_options.hpp"
#include "tools/canyon/progress.hpp"
#include "tools/canyon/recording_options.hpp"

namespace canyon::cli {
namespace {

// Exit codes, as the help text states them.
constexpr int kExitSkippedFrames = 3;
constexpr const char* kExitCodes =
    "Exit codes: 0 every scan has a pose; 3 some scans were skipped (corrupt, empty or all-zero; summary.json "
    "lists them); 1 an error, or with --strict a scan that cannot be used; 100 and up a bad command line. The "
    "outputs written so far are kept.";

struct OdometryOptions {
  std::string sequence;
  std::string output;
  double period = 0.1;
  std::size_t max_frames = 0;
  bool strict = false;
  PipelineOptions pipeline;
  RecordingOptions recording;
};

void print_table(const nlohmann::json& summary, const std::string& out) {
  if (summary["time_ms"].empty()) {
    std::printf("\nno frame was registered; outputs in %s\n", out.c_str());
    return;
  }
  std::printf("\n%-10s %8s %8s %8s %8s  (ms per frame)\n", "stage", "mean", "median", "p99", "max");
  for (const char* s : kStageNames) {
    const auto& t = summary["time_ms"][s];
    std::printf("%-10s %8.2f %8.2f %8.2f %8.2f\n", s, t["mean"].get<double>(), t["median"].get<double>(),
                t["p99"].get<double>(), t["max"].get<double>());
  }
  const auto& v = summary["verdicts"];
  std::printf("\nframes: %zu ok, %zu degenerate, %zu recovered, %zu failed (kept the prediction)",
              v["ok"].get<std::size_t>(), v["degenerate"].get<std::size_t>(), v["recovered"].get<std::size_t>(),
              v["failed"].get<std::size_t>());
  const auto& rec = summary["recovery"];
  if (rec["frames"].get<std::size_t>() > 0) {
    std::printf("; recovery ran on %zu frames, median %.1f ms", rec["frames"].get<std::size_t>(),
                rec["median_ms"].get<double>());
  }
  std::printf("\n");
  if (summary.contains("accuracy") && summary["accuracy"].contains("skipped")) {
    std::printf("\nagainst ground truth: skipped (%s)\n", summary["accuracy"]["skipped"].get<std::string>().c_str());
  } else if (summary.contains("accuracy")) {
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
  std::printf(
      "\n%zu frames (%zu scans skipped), %.1f frames/s; outputs in %s (poses_kitti.txt, poses_tum.txt, "
      "frames.csv, summary.json)\n",
      summary["frames"].get<std::size_t>(), summary["skipped_frames"].size(),
      summary["frames_per_second"].get<double>(), out.c_str());
}

int run(const OdometryOptions& o) {
  const OdometryParams params = resolve_params(o.pipeline);
  RecordingOptions recording = o.recording;
  show_index_progress(recording, "canyon odometry: indexing " + o.sequence);
  const Sequence sequence = open_sequence(o.sequence, o.period, recording);
  if (sequence.recording) print_recording_warnings(*sequence.recording, "odometry");
  auto backend = make_backend(o.pipeline);
  RunWriter writer(o.output);  // before the first frame: a folder that cannot be written fails now
  const std::size_t n = o.max_frames && o.max_frames < sequence.size() ? o.max_frames : sequence.size();
  std::fprintf(stderr, "canyon odometry: %zu scans of %s, method %s, backend %s\n", n, o.sequence.c_str(),
               params.method.c_str(), backend->name().c_str());
  Progress progress("odometry", n);
  RunOptions options;
  options.max_frames = n;
  options.strict = o.strict;
  options.progress = [&](std::size_t done, std::size_t) { progress.update(done); };
  options.on_frame = [&](const FrameResult& frame) { writer.add(frame); };
  options.on_skip = [&](const SkippedFrame& s) { progress.note("canyon odometry: warning: skipped " + s.reason); };
  const SequenceRun result = run_sequence(sequence, *backend, params, options);
  progress.finish();

  const RunAccuracy accuracy = evaluate_run_accuracy(sequence, result);
  if (!accuracy.skipped.empty()) progress.note("canyon odometry: accuracy skipped: " + accuracy.skipped);
  const RunDescription description{o.sequence, backend->name(), o.pipeline.threads, params};
  const nlohmann::json summary = make_summary(description, result, accuracy);
  writer.finish(summary);
  print_table(summary, o.output);
  if (result.skipped.empty()) return 0;
  progress.note("canyon odometry: " + std::to_string(result.skipped.size()) + " of " + std::to_string(n) +
                " scans skipped (summary.json lists them)");
  return kExitSkippedFrames;
}

}  // namespace

Command add_odometry_command(CLI::App& app) {
  auto o = std::make_shared<OdometryOptions>();
  CLI::App* sub = app.add_subcommand("odometry", "run LiDAR odometry over a sequence directory");
  sub->add_option("sequence", o->sequence,
                  "directory of scans (.pcd, .ply or KITTI .bin), or a recording (.bag, .mcap, .db3, rosbag2 "
                  "directory, Velodyne .pcap)")
      ->required();
  sub->add_option("-o,--output", o->output, "output directory")->required();
  sub->add_option("--period", o->period, "seconds between scans when neither times.txt nor file names give stamps")
      ->capture_default_str();
  sub->add_option("--max-frames", o->max_frames, "stop after this many frames (0: all)")->check(count_validator());
  sub->add_flag("--strict", o->strict, "stop at a scan that cannot be read or registered instead of skipping it");
  sub->footer(kExitCodes);
  add_pipeline_options(*sub, o->pipeline);
  add_recording_options(*sub, o->recording);
  return [o] { return run(*o); };
}

}  // namespace canyon::cli
