#include "benchmarks/registration/frame_step.hpp"

namespace canyon::bench {

std::unique_ptr<BackendTarget> prepare_target(const FrameStep& step, const PointCloud& raw_scan) {
  return step.target(*step.run(raw_scan, nullptr, Eigen::Isometry3d::Identity()).cloud);
}

TimedFrame run_frame_step(const FrameStep& step, const BackendTarget& target, const PointCloud& raw_scan,
                          const Eigen::Isometry3d& guess) {
  Stopwatch total;
  FrameOutcome frame = step.run(raw_scan, &target, guess);
  Stopwatch map;
  const auto next = step.target(*frame.cloud);
  next->size();  // a backend may build it asynchronously: the frame ends when it exists
  TimedFrame out;
  out.times = frame.times;
  out.times.map = map.lap();
  out.times.total = total.lap();
  out.T_target_source = frame.registration.T_target_source;
  out.iterations = frame.registration.iterations;
  out.converged = frame.registration.converged;
  return out;
}

}  // namespace canyon::bench
