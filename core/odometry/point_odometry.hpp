#pragma once
// The point-wise methods' odometry (icp, gicp, vgicp, ndt, ndt-omp, hybrid). One scan goes: deskew (optional)
// -> the frame step (downsample, covariances, registration against the previous frame or the local map from
// a constant-velocity guess) -> a health check; when it fails, hybrid's feature-wise motion, then recovery
// -> T_world_frame.
#include <deque>
#include <memory>
#include <optional>

#include "core/backend/backend.hpp"
#include "core/odometry/feature_motion.hpp"
#include "core/odometry/frame_step.hpp"
#include "core/odometry/odometry_pipeline.hpp"
#include "core/odometry/recovery.hpp"

namespace canyon {

class PointOdometry final : public OdometryPipeline {
 public:
  PointOdometry(Backend& backend, const OdometryParams& params);
  FrameResult add_frame(const PointCloud& scan, double stamp) override;
  const Trajectory& trajectory() const override { return trajectory_; }

 private:
  struct Keyframe {
    std::unique_ptr<BackendCloud> cloud;
    Eigen::Isometry3d T_world_keyframe;
  };

  bool is_new_keyframe(const Eigen::Isometry3d& T_world_frame) const;
  void rebuild_local_map();
  // A failed frame registered again from several hypotheses (core/odometry/recovery.hpp); r's registration
  // and health become the winner's when it passes the health check.
  void recover(FrameResult& r, const BackendCloud& cloud, const Eigen::Isometry3d& motion);
  // hybrid, for a frame that failed or was degenerate from the constant-velocity guess: the feature-wise motion
  // becomes the prediction (the pose a failed frame keeps, and what solution remapping holds in a degenerate
  // direction), and the frame registered from it takes its place when it passes the health check.
  void refine_coarse(FrameResult& r, const PointCloud& scan, const BackendCloud& cloud, const Eigen::Isometry3d& motion,
                     Eigen::Isometry3d& prediction);
  // The median share of points matched by the last good frames; 0 before there are three.
  double typical_inlier_ratio() const;

  OdometryParams params_;
  Backend& backend_;
  int host_threads_;  // the backend's, for the deskew table
  FrameStep step_;
  Recovery recovery_;
  std::unique_ptr<FeatureMotion> coarse_;  // hybrid's coarse step (Method::coarse), for frames that fail
  Trajectory trajectory_;
  // Poses are tracked where the sensor was mid-sweep when deskewing (core/odometry/deskew.hpp: sweep_middle),
  // at the stamp otherwise, and written out at the stamp; T_report_track_ makes the first frame's written
  // pose its stamp's, once the first motion is known.
  Eigen::Isometry3d T_world_last_ = Eigen::Isometry3d::Identity();  // the last frame's tracked pose
  Eigen::Isometry3d T_report_track_ = Eigen::Isometry3d::Identity();
  double first_middle_ = 0.0;         // seconds from the first scan's stamp to its middle
  bool reported_from_first_ = false;  // T_report_track_ is set
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  // T_prev_cur of the last frame, per period
  double last_period_ = 0.1;                                    // seconds

  // Scan-to-scan: the previous frame's target. Scan-to-model: the local map, in the newest keyframe's frame.
  std::unique_ptr<BackendTarget> target_;
  std::unique_ptr<BackendCloud> previous_;  // scan-to-scan: the cloud target_ was built from
  Eigen::Isometry3d T_world_target_ = Eigen::Isometry3d::Identity();
  std::deque<Keyframe> keyframes_;
  std::deque<double> recent_inlier_ratios_;
  // Scan-to-model with deskew: the first scan's deskew window, until a motion is known to undistort it with. It
  // is the first keyframe, and every frame up to a window of keyframes later registers to it.
  std::optional<DeskewWindow> first_window_;
  int failed_in_a_row_ = 0;
  bool restart_ = false;  // this frame restarts the track (kRestartAfterFailures)
};

}  // namespace canyon
