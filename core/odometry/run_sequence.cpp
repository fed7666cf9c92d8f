#include "core/odometry/run_sequence.hpp"

#include <chrono>

#include "core/types/error.hpp"

namespace canyon {
namespace {

// The scan's frame. Read errors name the frame already; the odometry's get it prefixed.
FrameResult add_scan(Odometry& odometry, const Sequence& sequence, std::size_t i, std::size_t& dropped) {
  ScanReadReport report;
  const PointCloud scan = sequence.read(i, &report);
  try {
    FrameResult frame = odometry.add_frame(scan, sequence.stamps[i]);
    dropped += report.dropped_nonfinite + report.dropped_zero;
    return frame;
  } catch (const InputError& e) {
    throw InputError("scan " + sequence.frame_name(i) + ": " + e.what());
  } catch (const BackendError& e) {
    throw BackendError("scan " + sequence.frame_name(i) + ": " + e.what());
  }
}

}  // namespace

SequenceRun run_sequence(const Sequence& sequence, Backend& backend, const OdometryParams& params,
                         const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t max_frames = options.max_frames;
  const std::size_t n = max_frames > 0 && max_frames < sequence.size() ? max_frames : sequence.size();
  Odometry odometry(backend, params);
  SequenceRun run;
  run.frames.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    bool added = true;
    try {
      run.frames.push_back(add_scan(odometry, sequence, i, run.dropped_points));
    } catch (const InputError& e) {
      if (options.strict) throw;
      added = false;
      run.skipped.push_back({i, sequence.frame_name(i), e.what()});
      if (options.on_skip) options.on_skip(run.skipped.back());
    }
    // Outside the try: an error of the caller's own (a full disk) is no reason to skip the scan.
    if (added) {
      run.frames.back().index = i;
      if (options.on_frame) options.on_frame(run.frames.back());
    }
    if (options.progress) options.progress(i + 1, n);
  }
  run.trajectory = odometry.trajectory();
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace canyon
