#pragma once
// Scan-to-scan odometry reduced to what one new frame costs: core's frame step (the raw scan uploaded,
// downsampled, its covariances, its registration against the previous frame's target) and its own target
// for the next frame, in the order the odometry runs them.
#include <Eigen/Geometry>
#include <memory>

#include "core/backend/backend.hpp"
#include "core/odometry/frame_step.hpp"

namespace canyon::bench {

struct FrameResult {
  double milliseconds = 0.0;  // wall clock, raw scan in to pose out
  int iterations = 0;
  Eigen::Isometry3d T_previous_frame = Eigen::Isometry3d::Identity();
};

class FramePipeline {
 public:
  FramePipeline(Backend& backend, const OdometryParams& params);
  FrameResult add(const PointCloud& raw_scan);

 private:
  FrameStep step_;
  std::unique_ptr<BackendTarget> target_;
};

}  // namespace canyon::bench
