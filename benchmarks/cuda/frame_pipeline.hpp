#pragma once
// Scan-to-scan odometry reduced to what one new frame costs: the raw scan uploaded, downsampled, its
// covariances, its own target (the next frame's), and its registration against the previous frame's
// target, ending with the pose on the host. The target is built before the registration so that, once the
// pose is known, no work of the frame is left on the device.
#include <Eigen/Geometry>
#include <memory>

#include "core/backend/backend.hpp"
#include "core/odometry/params.hpp"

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
  Backend& backend_;
  OdometryParams params_;
  std::unique_ptr<BackendTarget> target_;
};

}  // namespace canyon::bench
