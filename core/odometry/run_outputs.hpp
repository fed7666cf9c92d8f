#pragma once
// The files an odometry run leaves for the user's other tools: poses_kitti.txt and poses_tum.txt
// (T_world_frame), frames.csv (one row per frame: stage times, iterations, inliers, degeneracy signals,
// and for the feature-wise methods the feature counts and why scan-to-scan odometry stopped)
// and summary.json (parameters, canyon's version and git revision, timing statistics, accuracy, the
// scans skipped).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/odometry/run_accuracy.hpp"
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

nlohmann::json make_summary(const RunDescription& description, const SequenceRun& run, const RunAccuracy& accuracy);

// Writes the files as the run goes: each frame's poses and row are flushed when it is added, so a run
// that crashes or is killed leaves every finished frame on disk; summary.json comes last. Every write,
// flush and close is checked: an error (a full disk) throws InputError naming the file.
class RunWriter {
 public:
  // Creates `dir`, removes a previous summary.json and opens the three per-frame files, so a folder that
  // cannot be written fails before any frame is processed.
  explicit RunWriter(const std::filesystem::path& dir);

  void add(const FrameResult& frame);
  // Writes summary.json and closes every file.
  void finish(const nlohmann::json& summary);

 private:
  class File {
   public:
    File(const std::filesystem::path& dir, const char* name);
    void write(const std::string& text);
    void close();

   private:
    [[noreturn]] void fail() const;
    std::filesystem::path path_;
    std::unique_ptr<FILE, int (*)(FILE*)> file_;
  };

  std::filesystem::path dir_;
  File kitti_, tum_, frames_;
};

// The four files of a finished run at once.
void write_run_outputs(const std::filesystem::path& dir, const RunDescription& description, const SequenceRun& run,
                       const RunAccuracy& accuracy);

}  // namespace canyon
