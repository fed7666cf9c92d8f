#include "core/odometry/odometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/odometry/deskew.hpp"
#include "core/odometry/register_scans.hpp"
#include "core/registration/solver.hpp"
#include "core/types/error.hpp"

namespace canyon {

Odometry::Odometry(Backend& backend, const OdometryParams& params)
    : backend_(backend), params_(params), method_(find_method(params.method)) {
  validate(params_);
}

TargetParams Odometry::target_params() const { return TargetParams{method_.target, params_.voxel_resolution}; }

bool Odometry::is_new_keyframe(const Eigen::Isometry3d& T_world_frame) const {
  if (keyframes_.empty()) return true;
  const Eigen::Isometry3d delta = keyframes_.back().T_world_keyframe.inverse() * T_world_frame;
  return translation_norm(delta) >= params_.keyframes.translation ||
         rotation_angle(delta) * 180.0 / M_PI >= params_.keyframes.rotation_deg;
}

void Odometry::rebuild_local_map() {
  T_world_target_ = keyframes_.back().T_world_keyframe;
  std::vector<TargetPart> parts;
  for (const auto& kf : keyframes_) {
    parts.push_back({kf.cloud.get(), to_rigidf(T_world_target_.inverse() * kf.T_world_keyframe)});
  }
  target_ = backend_.build_target(parts, target_params());
}

FrameResult Odometry::add_frame(const PointCloud& scan, double stamp) {
  check_consistent(scan, "scan");
  Stopwatch total, stage;
  FrameResult r;
  r.index = trajectory_.size();
  r.stamp = stamp;
  r.raw_points = scan.size();
  const bool first = trajectory_.empty();
  const double period = first ? last_period_ : stamp - trajectory_.stamps.back();

  // preprocess
  std::unique_ptr<BackendCloud> raw;
  if (params_.deskew && scan.has_time() && !first) {
    raw = backend_.upload(deskew(scan, velocity_, last_period_));
  } else {
    raw = backend_.upload(scan);
  }
  std::unique_ptr<BackendCloud> cloud = backend_.downsample(*raw, params_.downsample);
  raw.reset();
  r.points = cloud->size();
  require_points(method_, params_, r.points, r.raw_points);
  r.times.preprocess = stage.lap();

  // features
  if (method_.needs_covariances) backend_.estimate_covariances(*cloud, params_.covariance);
  r.times.features = stage.lap();

  // optimize
  Eigen::Isometry3d T_world_frame = Eigen::Isometry3d::Identity();
  if (!first) {
    const Eigen::Isometry3d& T_world_prev = trajectory_.poses.back();
    const Eigen::Isometry3d prediction = T_world_prev * velocity_;
    r.registration = align(backend_, *target_, *cloud, T_world_target_.inverse() * prediction,
                           correspondence_params(params_), params_.solver);
    T_world_frame = T_world_target_ * r.registration.T_target_source;
    if (!T_world_frame.matrix().allFinite()) {
      throw InputError("registration of frame " + std::to_string(r.index) + " produced a non-finite pose");
    }
    velocity_ = T_world_prev.inverse() * T_world_frame;
    if (period > 0.0) last_period_ = period;
  }
  r.times.optimize = stage.lap();
  r.T_world_frame = T_world_frame;

  // map and mapping
  if (params_.deskew && scan.has_time() && !first) {
    // The scan was undistorted with the previous frame's motion; before it becomes a target, undistort it
    // again with its own, just estimated. Otherwise each target carries the last estimate's error and the
    // next registration inherits it, which diverges on a turning drive.
    cloud = backend_.downsample(*backend_.upload(deskew(scan, velocity_, last_period_)), params_.downsample);
    if (method_.needs_covariances) backend_.estimate_covariances(*cloud, params_.covariance);
  }
  if (params_.scan_to_model) {
    r.times.map = stage.lap();
    if (is_new_keyframe(T_world_frame)) {
      keyframes_.push_back({std::move(cloud), T_world_frame});
      while (int(keyframes_.size()) > params_.keyframes.window) keyframes_.pop_front();
      rebuild_local_map();
      r.keyframe = true;
    }
    r.times.mapping = stage.lap();
  } else {
    target_ = backend_.build_target({{cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}}, target_params());
    T_world_target_ = T_world_frame;
    r.times.map = stage.lap();
    r.keyframe = true;
  }
  r.times.total = total.lap();
  trajectory_.push_back(stamp, T_world_frame);
  return r;
}

}  // namespace canyon
