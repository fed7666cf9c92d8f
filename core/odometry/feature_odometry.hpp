#pragma once
// The LOAM family's odometry (shared/docs/loam-family.md): one scan goes
//   scan lines (rings, point times, range filter) -> features (edges, planes) ->
//   scan-to-scan odometry against the last frame's features (loam, aloam) ->
//   scan-to-map mapping against the feature map, from the odometry or a constant-velocity prediction ->
//   the features into the map -> T_world_frame.
// The variants differ only in their FeatureVariant (core/odometry/feature_variant.hpp).
//
// Poses: with deskew (loam) the odometry, like loam_velodyne's, tracks the sensor at each sweep's END, and
// T(s) interpolates the sweep's motion T_start_end for a point at fraction s; the frame's pose written out
// is the sweep's start (the scan's stamp, as for every other method): T_world_end * T_start_end^-1.
// Without deskew the scan is one rigid snapshot and the tracked pose is the frame's pose.
#include <memory>
#include <string>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/odometry/feature_variant.hpp"
#include "core/odometry/odometry_pipeline.hpp"

namespace canyon {

class FeatureOdometry final : public OdometryPipeline {
 public:
  // Throws InputError for a method that is not feature-wise. The backend must outlive the odometry.
  FeatureOdometry(Backend& backend, const OdometryParams& params);
  // Throws InputError for the start-up frames (loam.startup_frames) and, for LeGO-LOAM, a scan without a
  // ring field from a sensor without a known row layout; a scan without usable rings or features keeps the
  // prediction, with the reason in odometry_stop / registration.stop.
  FrameResult add_frame(const PointCloud& scan, double stamp) override;
  const Trajectory& trajectory() const override { return trajectory_; }
  // The motion expected from the first frame to the second (identity unless set): the scan-to-scan guess,
  // or F-LOAM's constant-velocity prediction. For `canyon register`'s initial guess.
  void set_initial_motion(const Eigen::Isometry3d& T_first_second);

 private:
  struct Odometry {
    Eigen::Isometry3d T_start_end;  // the sweep's motion (deskew) or the frame-to-frame motion
    RegistrationResult result;
  };

  Odometry scan_to_scan(features::FeatureSet& features, FrameResult& r);
  void extract(const PointCloud& scan, features::FeatureSet& f, std::vector<Vec3f>& outliers, FrameResult& r,
               Stopwatch& stage);
  RegistrationResult scan_to_map(const std::vector<Vec3f>& corners, const std::vector<Vec3f>& surfaces,
                                 const Eigen::Isometry3d& guess);
  bool mapping_due(bool first, double stamp) const;
  void remember(const std::vector<Vec3f>& corners, const std::vector<Vec3f>& surfaces,
                const Eigen::Isometry3d& T_world_sensor);

  Backend& backend_;
  FeatureVariant variant_;
  Trajectory trajectory_;
  std::size_t scans_seen_ = 0;
  std::size_t frames_ = 0;

  // Scan-to-scan reference: the last frame's less-sharp and less-flat clouds (at its sweep's end when
  // deskewing; the first frame's stay as measured, so the second frame is matched rigidly). Their ring
  // indices are built when this frame matches them, after its extraction has gone through the caches, so the
  // searches find more of them there.
  features::FeatureCloud last_less_sharp_, last_less_flat_;
  bool reference_at_end_ = false;
  Eigen::Isometry3d last_motion_ = Eigen::Isometry3d::Identity();  // the guess for the next scan-to-scan
  Eigen::Isometry3d T_world_odom_ = Eigen::Isometry3d::Identity();  // the odometry chain's tracked pose
  Eigen::Isometry3d T_map_odom_ = Eigen::Isometry3d::Identity();    // mapping's correction of the chain
  Eigen::Isometry3d tracked_ = Eigen::Isometry3d::Identity();   // the last frame's mapped pose
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  // its motion from the frame before
  std::unique_ptr<features::LegoFrontEnd> lego_;  // LeGO-LOAM's front end, with its reused buffers
  mapping::FeatureMap map_;
  mapping::KeyframeMap keyframes_;
  double last_mapping_stamp_ = 0.0;
  std::string lidar_;
  HealthParams health_;
  int mapping_outer_ = 0;
};

}  // namespace canyon
