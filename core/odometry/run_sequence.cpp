#include "core/odometry/run_sequence.hpp"

#include <chrono>

#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"

namespace canyon {

SequenceRun run_sequence(const Sequence& sequence, Backend& backend, const OdometryParams& params,
                         const ProgressFn& progress, std::size_t max_frames) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = max_frames > 0 && max_frames < sequence.scans.size() ? max_frames : sequence.scans.size();
  Odometry odometry(backend, params);
  SequenceRun run;
  run.frames.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& path = sequence.scans[i];
    ScanReadReport report;
    const PointCloud scan = read_scan(path, &report);
    run.dropped_points += report.dropped_nonfinite + report.dropped_zero;
    try {
      run.frames.push_back(odometry.add_frame(scan, sequence.stamps[i]));
    } catch (const InputError& e) {
      throw InputError("scan " + path.string() + ": " + e.what());
    } catch (const BackendError& e) {
      throw BackendError("scan " + path.string() + ": " + e.what());
    }
    if (progress) progress(i + 1, n);
  }
  run.trajectory = odometry.trajectory();
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace canyon
