#pragma once
// Reading back what one odometry run left in its directory (core/odometry/run_outputs.hpp), whether
// `canyon bench` wrote it in process or a workflow job ran `canyon odometry`: the report is computed from
// these files alone, so both paths give the same numbers.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/odometry/odometry.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::bench {

// A run of `canyon bench` that failed leaves failed.json instead of summary.json:
// {"sequence", "method", "backend", "error"}.
inline constexpr const char* kFailedRunFile = "failed.json";

struct RunFiles {
  std::filesystem::path dir;
  nlohmann::json summary;  // summary.json, or failed.json's content when there is no summary
  bool failed = false;
  Trajectory trajectory;            // poses_kitti.txt (exact digits), stamped from frames.csv
  std::vector<FrameResult> frames;  // frames.csv: index, stamp, point counts, stage times, iterations, converged
};

// The run's method and backend, from either file.
std::string run_method(const RunFiles& run);
std::string run_backend(const RunFiles& run);

// Throws InputError naming the directory when it holds neither a complete run nor failed.json.
RunFiles read_run_files(const std::filesystem::path& dir);

std::vector<FrameResult> read_frames_csv(const std::filesystem::path& path);

void write_failed_run(const std::filesystem::path& dir, const nlohmann::json& description, const std::string& error);

}  // namespace canyon::bench
