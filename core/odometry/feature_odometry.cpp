#include "core/odometry/feature_odometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/odometry/frame_health.hpp"
#include "core/odometry/scan_to_scan.hpp"
#include "core/parallel/host_tasks.hpp"
#include "core/registration/methods.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

using features::FeatureCloud;
using mapping::FeatureClass;

bool usable(const Eigen::Isometry3d& T) { return T.matrix().allFinite(); }

// loam_velodyne's TransformToEnd: p_end = T_start_end^-1 T(s) p, in blocks on the backend's host threads
// (each point on its own: the same result on any number).
void move_to_end(FeatureCloud& c, const Eigen::Isometry3d& T_start_end, int threads) {
  const SweepPose pose = sweep_pose(T_start_end);
  const Rigidf T_end_start = to_rigidf(T_start_end.inverse());
  const std::size_t blocks = block_count(c.size(), threads, 2048);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(c.size(), blocks, b);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      c.points[i] = apply(T_end_start, apply(interpolate_pose(pose, c.s[i]), c.points[i]));
      c.s[i] = 1.0f;
    }
  });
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
    : backend_(backend),
      variant_(feature_variant(params.method, params.loam)),
      map_(variant_.map),
      keyframes_(variant_.keyframes),
      lidar_(params.loam.lidar),
      health_(params.health) {
  if (variant_.range_image)
    lego_ = std::make_unique<features::LegoFrontEnd>(variant_.image, variant_.lego, backend.host_threads());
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
  Odometry out;
  const features::ScanReference corners(std::move(last_less_sharp_), backend_.host_threads());
  const features::ScanReference surfaces(std::move(last_less_flat_), backend_.host_threads());
  out.result = match_last_frame(backend_, variant_, f, corners, surfaces, last_motion_);
  out.T_start_end = out.result.T_target_source;
  r.odometry_stop = out.result.stop;
  return out;
}

RegistrationResult FeatureOdometry::scan_to_map(const std::vector<Vec3f>& corners, const std::vector<Vec3f>& surfaces,
                                                const Eigen::Isometry3d& guess) {
  RegistrationResult result;
  result.T_target_source = guess;
  // The map points a search can see: the feature map's window, or the keyframes' local map.
  std::unique_ptr<features::MapNeighbors> map_corners, map_surfaces;
  if (variant_.keyframe_map) {
    std::vector<Vec3f> local_corners, local_surfaces;
    keyframes_.local_map(guess.translation(), local_corners, local_surfaces);
    map_corners = std::make_unique<features::CloudNeighbors>(
        voxel_centroids(backend_, local_corners, variant_.map.corner_leaf), backend_.host_threads());
    map_surfaces = std::make_unique<features::CloudNeighbors>(
        voxel_centroids(backend_, local_surfaces, variant_.map.surface_leaf), backend_.host_threads());
  } else {
    map_.set_window(guess);
    map_corners = std::make_unique<features::FeatureMapNeighbors>(map_, FeatureClass::kCorner);
    map_surfaces = std::make_unique<features::FeatureMapNeighbors>(map_, FeatureClass::kSurface);
  }
  if (map_corners->size() <= variant_.min_map_corners || map_surfaces->size() <= variant_.min_map_surfaces) {
    result.stop = "skipped: the map around the sensor has " + std::to_string(map_corners->size()) + " corners and " +
                  std::to_string(map_surfaces->size()) + " surface points (needs more than " +
                  std::to_string(variant_.min_map_corners) + " and " + std::to_string(variant_.min_map_surfaces) +
                  "); kept the prediction";
    return result;
  }
  FeatureSolverParams params = variant_.mapping;
  if (variant_.mapping_outer_start > 0) {
    params.max_iterations = mapping_outer_ * params.reassociate_every;
    mapping_outer_ = std::max(variant_.mapping_outer_min, mapping_outer_ - 1);
  }
  // Keeping each query's neighbourhood (MapMatcher) pays on the real HDL-32E pair with loam_velodyne's 10
  // associations and F-LOAM's first 12, and loses with A-LOAM's 2.
  const bool reuse = params.max_iterations >= 3 * params.reassociate_every;
  const features::MapMatcher edge_matcher(corners, *map_corners, FeatureFactorKind::kLine, variant_.map_match, reuse);
  const features::MapMatcher plane_matcher(surfaces, *map_surfaces, FeatureFactorKind::kPlane, variant_.map_match,
                                           reuse);
  result = align_features(backend_, {&edge_matcher, &plane_matcher}, guess, params);
  if (!usable(result.T_target_source)) {
    result.T_target_source = guess;
    result.converged = false;
    result.stop = "non-finite pose, kept the prediction";
  }
  return result;
}

void FeatureOdometry::extract(const PointCloud& scan, features::FeatureSet& f, std::vector<Vec3f>& outliers,
                              FrameResult& r, Stopwatch& stage) {
  if (lego_) {
    // The range image and its segmentation are LeGO-LOAM's preprocessing; its features follow.
    const features::LegoFeatures& out = lego_->process(scan);
    r.points = lego_->segmented().size();
    f = out.features;
    outliers = out.outliers;
    // The front end's own clock splits its time: the features' part, the rest as preprocessing.
    const double ms = stage.lap();
    r.times.features = std::min(ms, lego_->timing().features);
    r.times.preprocess = ms - r.times.features;
    if (f.sharp.empty() && f.flat.empty()) throw InputError("the segmented scan has no edge and no ground point");
    return;
  }
  const features::ScanLines lines = features::make_scan_lines(scan, variant_.lines, backend_.host_threads());
  r.points = lines.size();
  r.times.preprocess = stage.lap();
  f = features::extract_features(lines, variant_.extraction, nullptr, backend_.host_threads());
  outliers.clear();
  r.times.features = stage.lap();
}

bool FeatureOdometry::mapping_due(bool first, double stamp) const {
  if (first) return true;
  // LeGO-LOAM: at least mapping_interval since the last mapping; loam_velodyne: every mapping_every-th
  // odometry frame after the first (the 2nd, 4th, ...).
  if (variant_.mapping_interval > 0.0) return stamp - last_mapping_stamp_ >= variant_.mapping_interval - 1e-6;
  const std::size_t every = std::size_t(variant_.mapping_every);
  return frames_ % every == every - 1;
}

void FeatureOdometry::remember(const std::vector<Vec3f>& corners, const std::vector<Vec3f>& surfaces,
                               const Eigen::Isometry3d& T_world_sensor) {
  if (variant_.keyframe_map) {
    keyframes_.add(T_world_sensor, to_world(corners, T_world_sensor), to_world(surfaces, T_world_sensor));
    return;
  }
  // The classes fill on two threads: an insert is serial within a class, and A-LOAM inserts every frame.
  run_tasks(2, backend_.host_threads(), [&](std::size_t c) {
    const FeatureClass cls = c == 0 ? FeatureClass::kCorner : FeatureClass::kSurface;
    map_.insert(cls, to_world(c == 0 ? corners : surfaces, T_world_sensor), T_world_sensor);
  });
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
  if (lego_ && !variant_.image.elevation_layout && !scan.has_ring()) {
    // Not a bad scan but a sensor the range image cannot place: every scan would fail the same way.
    throw InputError("the scan has no `ring` field, and loam.lidar '" + lidar_ +
                     "' has no known row layout for LeGO-LOAM's range image (hdl32e, vlp16 do)");
  }
  features::FeatureSet f;
  std::vector<Vec3f> outliers;  // LeGO-LOAM's unclustered points, extra surfaces for the mapping
  std::string no_features;
  try {
    extract(scan, f, outliers, r, stage);
  } catch (const InputError& e) {
    no_features = std::string("no features: ") + e.what();
    r.times.preprocess += stage.lap();
  }
  r.features = {f.sharp.size(), f.less_sharp.size(), f.flat.size(), f.less_flat.size()};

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
    move_to_end(f.less_sharp, odometry.T_start_end, backend_.host_threads());
    move_to_end(f.less_flat, odometry.T_start_end, backend_.host_threads());
  }
  if (variant_.scan_to_scan) {
    last_less_sharp_ = f.less_sharp;
    last_less_flat_ = f.less_flat;
  }
  reference_at_end_ = variant_.deskew && !first;
  r.times.optimize = stage.lap();

  // mapping: scan-to-map from the guess, then the frame's features into the map.
  Eigen::Isometry3d tracked = guess;
  if (mapping_due(first, stamp)) {
    const FeatureCloud& c = variant_.stack_less ? f.less_sharp : f.sharp;
    const FeatureCloud& s = variant_.stack_less ? f.less_flat : f.flat;
    std::vector<Vec3f> surface_points = s.points;
    surface_points.insert(surface_points.end(), outliers.begin(), outliers.end());
    const std::vector<Vec3f> corners = voxel_centroids(backend_, c.points, variant_.stack_corner_leaf);
    const std::vector<Vec3f> surfaces = voxel_centroids(backend_, surface_points, variant_.stack_surface_leaf);
    if (first) {
      r.registration.stop = "first frame: starts the map";
    } else {
      r.registration = scan_to_map(corners, surfaces, guess);
      tracked = r.registration.T_target_source;
    }
    remember(corners, surfaces, tracked);
    T_map_odom_ = tracked * T_world_odom.inverse();
    last_mapping_stamp_ = stamp;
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
  r.health = assess_frame(r, false, health_);
  r.times.total = total.lap();
  trajectory_.push_back(stamp, r.T_world_frame);
  return r;
}

}  // namespace canyon
