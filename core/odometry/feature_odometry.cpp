#include "core/odometry/feature_odometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/registration/methods.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

using features::FeatureCloud;
using mapping::FeatureClass;

bool usable(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

// Every point as if measured at the sweep's end: the rigid case.
void make_rigid(FeatureCloud& c) { std::fill(c.s.begin(), c.s.end(), 1.0f); }

// loam_velodyne's TransformToEnd: p_end = T_start_end^-1 T(s) p.
void move_to_end(FeatureCloud& c, const Eigen::Isometry3d& T_start_end) {
  const SweepPose pose = sweep_pose(T_start_end);
  const Rigidf T_end_start = to_rigidf(T_start_end.inverse());
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.points[i] = apply(T_end_start, apply(interpolate_pose(pose, c.s[i]), c.points[i]));
    c.s[i] = 1.0f;
  }
}

// loam_velodyne's accumulateRotation with its ad-hoc gain on yaw and on the forward translation (NOTE C.2).
Eigen::Isometry3d with_gain(const Eigen::Isometry3d& T, double gain) {
  if (gain == 1.0) return T;
  const Eigen::Matrix3d R = T.rotation();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = (Eigen::AngleAxisd(gain * yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  out.translation() = T.translation();
  out.translation().x() *= gain;
  return out;
}

// PCL's VoxelGrid (centroid per leaf) through the backend's downsampling.
std::vector<Vec3f> voxel_centroids(Backend& backend, const std::vector<Vec3f>& points, float leaf) {
  if (leaf <= 0.0f || points.empty()) return points;
  PointCloud cloud;
  cloud.points = points;
  return backend.download(*backend.downsample(*backend.upload(cloud), DownsampleParams{leaf, 0.0f, 1e9f})).points;
}

std::vector<Vec3f> to_world(const std::vector<Vec3f>& points, const Eigen::Isometry3d& T_world_sensor) {
  const Rigidf T = to_rigidf(T_world_sensor);
  std::vector<Vec3f> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = apply(T, points[i]);
  return out;
}

}  // namespace

FeatureOdometry::FeatureOdometry(Backend& backend, const OdometryParams& params)
    : backend_(backend), variant_(feature_variant(params.method, params.loam)), map_(variant_.map) {
  if (!runs_on(find_method(params.method), backend.name())) {
    throw InputError(params.method + " does not run on the " + backend.name() + " backend");
  }
  mapping_outer_ = variant_.mapping_outer_start;
}

void FeatureOdometry::set_initial_motion(const Eigen::Isometry3d& T_first_second) {
  last_motion_ = T_first_second;
  velocity_ = T_first_second;
}

FeatureOdometry::Odometry FeatureOdometry::scan_to_scan(features::FeatureSet& f, FrameResult& r) {
  Odometry out{last_motion_, {}};
  if (last_corners_->size() <= variant_.min_last_corners || last_surfaces_->size() <= variant_.min_last_surfaces) {
    r.odometry_stop = "skipped: the last frame has " + std::to_string(last_corners_->size()) + " less-sharp and " +
                      std::to_string(last_surfaces_->size()) + " less-flat points (needs more than " +
                      std::to_string(variant_.min_last_corners) + " and " +
                      std::to_string(variant_.min_last_surfaces) + "); kept the prediction";
    return out;
  }
  const features::ScanEdgeMatcher edges(f.sharp, *last_corners_, variant_.scan_match);
  const features::ScanPlaneMatcher planes(f.flat, *last_surfaces_, variant_.scan_match);
  out.result = align_features(backend_, {&edges, &planes}, last_motion_, variant_.odometry);
  if (!usable(out.result.T_target_source)) {
    out.result.T_target_source = last_motion_;
    out.result.converged = false;
    out.result.stop = "non-finite pose, kept the prediction";
  }
  out.T_start_end = out.result.T_target_source;
  r.odometry_stop = out.result.stop;
  return out;
}

RegistrationResult FeatureOdometry::scan_to_map(const std::vector<Vec3f>& corners, const std::vector<Vec3f>& surfaces,
                                                const Eigen::Isometry3d& guess) {
  RegistrationResult result;
  result.T_target_source = guess;
  map_.set_window(guess);
  const std::size_t map_corners = map_.window_size(FeatureClass::kCorner);
  const std::size_t map_surfaces = map_.window_size(FeatureClass::kSurface);
  if (map_corners <= variant_.min_map_corners || map_surfaces <= variant_.min_map_surfaces) {
    result.stop = "skipped: the map window has " + std::to_string(map_corners) + " corners and " +
                  std::to_string(map_surfaces) + " surface points (needs more than " +
                  std::to_string(variant_.min_map_corners) + " and " + std::to_string(variant_.min_map_surfaces) +
                  "); kept the prediction";
    return result;
  }
  const features::MapMatcher edge_matcher(corners, map_, FeatureClass::kCorner, variant_.map_match);
  const features::MapMatcher plane_matcher(surfaces, map_, FeatureClass::kSurface, variant_.map_match);
  FeatureSolverParams params = variant_.mapping;
  if (variant_.mapping_outer_start > 0) {
    params.max_iterations = mapping_outer_ * params.reassociate_every;
    mapping_outer_ = std::max(variant_.mapping_outer_min, mapping_outer_ - 1);
  }
  result = align_features(backend_, {&edge_matcher, &plane_matcher}, guess, params);
  if (!usable(result.T_target_source)) {
    result.T_target_source = guess;
    result.converged = false;
    result.stop = "non-finite pose, kept the prediction";
  }
  return result;
}

FrameResult FeatureOdometry::add_frame(const PointCloud& scan, double stamp) {
  check_consistent(scan, "scan");
  if (scans_seen_++ < std::size_t(variant_.startup_frames)) {
    throw InputError("start-up: the first " + std::to_string(variant_.startup_frames) +
                     " scans are not used (loam.startup_frames, loam_velodyne's systemDelay)");
  }
  Stopwatch total;
  Stopwatch stage;
  FrameResult r;
  r.index = trajectory_.size();
  r.stamp = stamp;
  r.raw_points = scan.size();

  // preprocess and features. A scan without usable rings has no features: its stages keep the prediction.
  features::FeatureSet f;
  std::string no_features;
  try {
    const features::ScanLines lines = features::make_scan_lines(scan, variant_.lines);
    r.points = lines.size();
    r.times.preprocess = stage.lap();
    f = features::extract_features(lines, variant_.extraction);
  } catch (const InputError& e) {
    no_features = std::string("no features: ") + e.what();
    r.times.preprocess = stage.lap();
  }
  r.features = {f.sharp.size(), f.less_sharp.size(), f.flat.size(), f.less_flat.size()};
  r.times.features = stage.lap();

  // optimize: scan-to-scan odometry. Until the reference lies at its sweep's end the match is rigid.
  const bool first = frames_ == 0;
  const bool deskewing = variant_.deskew && reference_at_end_;
  if (!deskewing) {
    make_rigid(f.sharp);
    make_rigid(f.flat);
  }
  Odometry odometry{last_motion_, {}};
  if (variant_.scan_to_scan && !first) odometry = scan_to_scan(f, r);
  if (!no_features.empty()) r.odometry_stop = no_features;
  Eigen::Isometry3d T_world_odom = T_world_odom_;
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  if (variant_.scan_to_scan) {
    if (!first) {
      Eigen::Isometry3d step = with_gain(odometry.T_start_end, variant_.accumulation_gain);
      // The second frame was matched at its start; the tracked pose is its end.
      if (variant_.deskew && !reference_at_end_) step = step * odometry.T_start_end;
      T_world_odom = T_world_odom_ * step;
    }
    guess = T_map_odom_ * T_world_odom;
  } else if (!first) {
    guess = tracked_ * velocity_;  // F-LOAM's constant-velocity prediction
  }
  if (variant_.deskew && !first) {
    move_to_end(f.less_sharp, odometry.T_start_end);
    move_to_end(f.less_flat, odometry.T_start_end);
  }
  if (variant_.scan_to_scan) {
    last_corners_ = std::make_unique<features::ScanReference>(f.less_sharp);
    last_surfaces_ = std::make_unique<features::ScanReference>(f.less_flat);
  }
  reference_at_end_ = variant_.deskew && !first;
  r.times.optimize = stage.lap();

  // mapping: scan-to-map from the guess, then the frame's features into the map.
  Eigen::Isometry3d tracked = guess;
  // The first frame starts the map; then mapping takes every mapping_every-th odometry frame (loam_velodyne
  // hands its mapping the 2nd, 4th, ... frames after the first).
  const std::size_t every = std::size_t(variant_.mapping_every);
  if (first || frames_ % every == every - 1) {
    const FeatureCloud& c = variant_.stack_less ? f.less_sharp : f.sharp;
    const FeatureCloud& s = variant_.stack_less ? f.less_flat : f.flat;
    const std::vector<Vec3f> corners = voxel_centroids(backend_, c.points, variant_.stack_corner_leaf);
    const std::vector<Vec3f> surfaces = voxel_centroids(backend_, s.points, variant_.stack_surface_leaf);
    if (first) {
      r.registration.stop = "first frame: starts the map";
    } else {
      r.registration = scan_to_map(corners, surfaces, guess);
      tracked = r.registration.T_target_source;
    }
    map_.insert(FeatureClass::kCorner, to_world(corners, tracked), tracked);
    map_.insert(FeatureClass::kSurface, to_world(surfaces, tracked), tracked);
    T_map_odom_ = tracked * T_world_odom.inverse();
    r.keyframe = true;
  } else {
    r.registration = odometry.result;
  }
  if (!no_features.empty() && !first) r.registration.stop = no_features + "; kept the prediction";
  r.times.mapping = stage.lap();

  T_world_odom_ = T_world_odom;
  last_motion_ = odometry.T_start_end;
  if (!first) velocity_ = tracked_.inverse() * tracked;
  tracked_ = tracked;
  r.T_world_frame = variant_.deskew && !first ? tracked * odometry.T_start_end.inverse() : tracked;
  ++frames_;
  r.times.total = total.lap();
  trajectory_.push_back(stamp, r.T_world_frame);
  return r;
}

}  // namespace canyon
