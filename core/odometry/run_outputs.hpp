#pragma once
// The files an odometry run leaves for the user's other tools: poses_kitti.txt and poses_tum.txt
// (T_world_frame), frames.csv (one row per frame: stage times, iterations, inliers, degeneracy signals)
// and summary.json (parameters, canyon's version and git revision, timing statistics, accuracy).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/odometry/accuracy.hpp"
#include "core/odometry/run_sequence.hpp"

namespace canyon {

struct RunDescription {
  std::string sequence;
  std::string backend;
  int threads = 0;
  OdometryParams params;
};

// Per stage: mean, median, min, max, p99 (ms) and the count of Tukey outliers (above Q3 + 1.5 IQR).
nlohmann::json timing_summary(const std::vector<FrameResult>& frames);

void write_frames_csv(const std::filesystem::path& path, const std::vector<FrameResult>& frames);

nlohmann::json make_summary(const RunDescription& description, const SequenceRun& run,
                            const std::optional<AccuracyReport>& accuracy);

// Creates `dir` and writes the four files.
void write_run_outputs(const std::filesystem::path& dir, const RunDescription& description, const SequenceRun& run,
                       const std::optional<AccuracyReport>& accuracy);

}  // namespace canyon
