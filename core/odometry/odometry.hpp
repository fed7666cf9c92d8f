#pragma once
// Frame in, pose out. One scan goes: deskew (optional) -> backend downsample -> covariances -> registration
// against the previous frame (or the local map) from a constant-velocity guess -> T_world_frame.
#include <deque>
#include <memory>

#include "core/backend/backend.hpp"
#include "core/odometry/frame_step.hpp"
#include "core/odometry/params.hpp"
#include "core/odometry/stage_times.hpp"
#include "core/registration/methods.hpp"
#include "core/registration/result.hpp"
#include "core/types/trajectory.hpp"

namespace canyon {

struct FrameResult {
  std::size_t index = 0;  // frames added before this one; run_sequence sets the scan's index in the sequence
  double stamp = 0.0;
  Eigen::Isometry3d T_world_frame = Eigen::Isometry3d::Identity();
  RegistrationResult registration;  // of this frame to its target (empty for the first frame)
  StageTimes times;
  std::size_t raw_points = 0;
  std::size_t points = 0;  // after range filter and downsampling
  bool keyframe = false;
};

class Odometry {
 public:
  // The backend must outlive the odometry. Throws InputError for invalid parameters.
  Odometry(Backend& backend, const OdometryParams& params);

  // Throws InputError when the scan is too small for the method (fewer points than covariance
  // estimation needs, or too few correspondences to constrain the pose); the odometry is then unchanged,
  // so the caller may skip the scan and go on. A registration that ends at a non-finite pose keeps the
  // constant-velocity prediction and is marked unconverged.
  FrameResult add_frame(const PointCloud& scan, double stamp);

  const Trajectory& trajectory() const { return trajectory_; }
  const OdometryParams& params() const { return params_; }

 private:
  struct Keyframe {
    std::unique_ptr<BackendCloud> cloud;
    Eigen::Isometry3d T_world_keyframe;
  };

  bool is_new_keyframe(const Eigen::Isometry3d& T_world_frame) const;
  void rebuild_local_map();

  OdometryParams params_;
  FrameStep step_;
  Trajectory trajectory_;
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  // T_prev_cur of the last frame, per period
  double last_period_ = 0.1;                                    // seconds

  // Scan-to-scan: the previous frame's target. Scan-to-model: the local map, in the newest keyframe's frame.
  std::unique_ptr<BackendTarget> target_;
  Eigen::Isometry3d T_world_target_ = Eigen::Isometry3d::Identity();
  std::deque<Keyframe> keyframes_;
};

}  // namespace canyon
