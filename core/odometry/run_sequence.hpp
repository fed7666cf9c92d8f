#pragma once
// A whole sequence through the odometry: read each scan, add it, report progress. What `canyon odometry`
// and the benchmark suite run.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/io/sequence.hpp"
#include "core/odometry/odometry.hpp"

namespace canyon {

// A scan that could not be read or registered (corrupt, empty, every point (0,0,0)); it has no pose.
struct SkippedFrame {
  std::size_t index = 0;  // in the sequence
  std::string frame;      // the scan file, or the recording's message (Sequence::frame_name)
  std::string reason;     // the InputError, which names the frame
};

struct SequenceRun {
  std::vector<FrameResult> frames;  // the registered frames; FrameResult::index is the scan's index in the sequence
  Trajectory trajectory;            // one pose per registered frame
  std::vector<SkippedFrame> skipped;
  std::size_t dropped_points = 0;  // NaN/Inf and (0,0,0) points dropped by the readers
  double wall_seconds = 0.0;
};

// Called after every scan with (scans done, scans in all).
using ProgressFn = std::function<void(std::size_t, std::size_t)>;

struct RunOptions {
  std::size_t max_frames = 0;  // 0 runs every scan
  // A scan that throws InputError is skipped, and the odometry goes on from the last frame; strict
  // rethrows instead. A BackendError always ends the run.
  bool strict = false;
  ProgressFn progress;
  std::function<void(const FrameResult&)> on_frame;  // after each registered frame, to write it out at once
  std::function<void(const SkippedFrame&)> on_skip;  // after each skipped scan
};

// Errors name the scan file they came from.
SequenceRun run_sequence(const Sequence& sequence, Backend& backend, const OdometryParams& params,
                         const RunOptions& options = {});

}  // namespace canyon
