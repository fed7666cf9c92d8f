#pragma once
// A whole sequence through the odometry: read each scan, add it, report progress. What `canyon odometry`
// and the benchmark suite run.
#include <functional>
#include <vector>

#include "core/io/sequence.hpp"
#include "core/odometry/odometry.hpp"

namespace canyon {

struct SequenceRun {
  std::vector<FrameResult> frames;
  Trajectory trajectory;
  std::size_t dropped_points = 0;  // NaN/Inf and (0,0,0) points dropped by the readers
  double wall_seconds = 0.0;
};

// Called after every frame with (frames done, frames in all).
using ProgressFn = std::function<void(std::size_t, std::size_t)>;

// Errors name the scan file they came from. max_frames 0 runs every scan.
SequenceRun run_sequence(const Sequence& sequence, Backend& backend, const OdometryParams& params,
                         const ProgressFn& progress = {}, std::size_t max_frames = 0);

}  // namespace canyon
