#pragma once
// One new frame of scan-to-scan odometry, timed by stage: core's FrameStep (what the odometry runs: raw
// scan in, downsampled, covariances, registered against the previous frame) plus the new frame's own target
// for the next frame, which the odometry builds next.
#include <Eigen/Geometry>
#include <memory>

#include "core/odometry/frame_step.hpp"

namespace canyon::bench {

struct TimedFrame {
  StageTimes times;
  Eigen::Isometry3d T_target_source;
  int iterations;
  bool converged;
};

// `target` is the previous frame's target structure; the new frame's is built and dropped.
TimedFrame run_frame_step(const FrameStep& step, const BackendTarget& target, const PointCloud& raw_scan,
                          const Eigen::Isometry3d& guess);

// The previous frame's target, prepared as the odometry would have.
std::unique_ptr<BackendTarget> prepare_target(const FrameStep& step, const PointCloud& raw_scan);

}  // namespace canyon::bench
