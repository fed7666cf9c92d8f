#pragma once
// Every number the report shows about a sequence and its runs, as the JSON of REPORT/summary.json: the
// tables and the figures are both drawn from it.
//   With ground truth: evo's RPE over pairs (k, k+1) (translation m, rotation deg; and over pairs a
//   given path length apart), APE after SE(3) alignment (origin alignment on a straight drive, see
//   core/odometry/accuracy.hpp), the KITTI drift metric on drives of 100 m or more, per-frame errors,
//   and the trajectory aligned as the APE aligns it.
//   Without: the consistency score (tools/bench/consistency.hpp) and the raw trajectory.
//   Always: per-stage time statistics and Tukey boxes of the per-frame error (or consistency) and time.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/sequence.hpp"
#include "tools/bench/run_files.hpp"

namespace canyon::bench {

struct EvaluationSettings {
  double delta_meters = 0.0;  // > 0 adds RPE over pairs this many metres of path apart
};

// label, path, frames evaluated (the longest run's), the ground truth's positions and path length, and
// the factors of tools/bench/frame_factors.hpp when there is ground truth.
nlohmann::json describe_sequence(const std::string& label, const Sequence& sequence, std::size_t frames);

// `run.dir` is recorded relative to `report_dir`.
nlohmann::json evaluate_run(const RunFiles& run, const std::filesystem::path& report_dir, const Sequence& sequence,
                            const EvaluationSettings& settings);

}  // namespace canyon::bench
