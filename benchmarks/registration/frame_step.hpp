#pragma once
// The work canyon does for one new frame of scan-to-scan odometry, timed by stage: the raw scan in,
// downsampled, its covariances, the registration against the previous frame, and its own target
// structure for the next frame.
#include <Eigen/Geometry>
#include <memory>

#include "core/backend/backend.hpp"
#include "core/odometry/params.hpp"
#include "core/odometry/stage_times.hpp"

namespace canyon::bench {

struct FrameStep {
  StageTimes times;
  Eigen::Isometry3d T_target_source;
  int iterations;
};

// `target` is the previous frame's target structure; the new frame's is built and dropped.
FrameStep run_frame_step(Backend& backend, const BackendTarget& target, const PointCloud& raw_scan,
                         const Eigen::Isometry3d& guess, const OdometryParams& params);

// The previous frame's target, prepared as the odometry would have.
std::unique_ptr<BackendTarget> prepare_target(Backend& backend, const PointCloud& raw_scan,
                                              const OdometryParams& params);

}  // namespace canyon::bench
