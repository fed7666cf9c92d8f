#include "core/odometry/point_odometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/se3.hpp"
#include "core/odometry/deskew.hpp"
#include "core/odometry/frame_health.hpp"
#include "core/registration/methods.hpp"

namespace canyon {
namespace {

// The frames whose median share of matched points is a frame's yardstick (health.min_relative_inlier_ratio).
constexpr std::size_t kRecentFrames = 10;

// Frames failing in a row before the track is taken as lost: the target (scan-to-scan) or the local map
// (scan-to-model) then starts again from the last of them, at its predicted pose, so that the frames after it
// are registered to a scan that overlaps them rather than to one the sensor has left behind.
constexpr int kRestartAfterFailures = 2;

// Beyond this many periods without a frame, extrapolating the last motion says nothing more.
constexpr int kMaxExtrapolatedPeriods = 10;

// Whole periods from the last frame to this one: more than 1 when scans were skipped or dropped, so that
// the constant-velocity guess covers each. Stamps a little off the period round to 1.
int periods_since_last_frame(double period, double last_period) {
  if (!(period > 0.0)) return 1;
  return int(std::lround(std::clamp(period / last_period, 1.0, double(kMaxExtrapolatedPeriods))));
}

}  // namespace

PointOdometry::PointOdometry(Backend& backend, const OdometryParams& params)
    : params_(params),
      backend_(backend),
      host_threads_(backend.host_threads()),
      step_(backend, params),
      recovery_(backend, params) {
  const Method& method = find_method(params.method);
  if (!method.coarse.empty()) coarse_ = std::make_unique<FeatureMotion>(backend, method.coarse, params.loam);
}

bool PointOdometry::is_new_keyframe(const Eigen::Isometry3d& T_world_frame) const {
  if (keyframes_.empty()) return true;
  const Eigen::Isometry3d delta = keyframes_.back().T_world_keyframe.inverse() * T_world_frame;
  return translation_norm(delta) >= params_.keyframes.translation ||
         rotation_angle(delta) * 180.0 / M_PI >= params_.keyframes.rotation_deg;
}

void PointOdometry::rebuild_local_map() {
  T_world_target_ = keyframes_.back().T_world_keyframe;
  std::vector<TargetPart> parts;
  for (const auto& kf : keyframes_) {
    parts.push_back({kf.cloud.get(), to_rigidf(T_world_target_.inverse() * kf.T_world_keyframe)});
  }
  target_ = step_.target(parts);
  recovery_.set_target(std::move(parts));
}

void PointOdometry::recover(FrameResult& r, const BackendCloud& cloud, const Eigen::Isometry3d& motion) {
  Stopwatch time;
  const std::vector<Hypothesis> hypotheses =
      recovery_hypotheses(T_world_target_.inverse() * T_world_last_, motion, params_.recovery);
  FrameResult candidate = r;
  auto judge = [&](const RegistrationResult& registration, double typical) {
    candidate.registration = registration;
    return assess_frame(candidate, true, params_.health, typical);
  };
  const double typical = typical_inlier_ratio();
  RecoveryOutcome outcome = recovery_.run(step_, *target_, cloud, hypotheses, [&](const RegistrationResult& g) {
    return judge(g, typical).verdict != FrameVerdict::kFailed;
  });
  r.recovery = {outcome.tried, time.lap(), outcome.hypothesis};
  r.times.optimize += r.recovery.ms;
  if (outcome.accepted) {
    r.registration = std::move(outcome.registration);
    r.health = {FrameVerdict::kRecovered, "from " + outcome.hypothesis + " (" + r.health.reason + ")"};
    return;
  }
  // No hypothesis matched as many points as the recent frames did. When the frame's own registration, or the
  // best hypothesis, still passes the absolute tests, the scene changed (every hypothesis ends at the same
  // share): that registration stands.
  RegistrationResult best = r.registration;
  if (!outcome.hypothesis.empty() && better_registration(outcome.registration, best)) {
    best = std::move(outcome.registration);
  }
  const FrameHealth absolute = judge(best, 0.0);
  if (absolute.verdict == FrameVerdict::kFailed) {
    r.health.reason += "; " + std::to_string(outcome.tried) + " hypotheses failed too";
    return;
  }
  r.registration = std::move(best);
  r.health = {absolute.verdict, r.health.reason + "; no hypothesis matched more"};
}

void PointOdometry::refine_coarse(FrameResult& r, const PointCloud& scan, const BackendCloud& cloud,
                                  const Eigen::Isometry3d& motion, Eigen::Isometry3d& prediction) {
  const MotionEstimate coarse = coarse_->estimate(scan, motion);
  r.odometry_stop = coarse.stop;
  r.times.features += coarse.features_ms;
  r.times.optimize += coarse.optimize_ms;
  if (!coarse.matched) return;
  prediction = T_world_last_ * coarse.motion;
  Stopwatch time;
  FrameResult candidate = r;
  candidate.registration = step_.align(*target_, cloud, T_world_target_.inverse() * prediction);
  r.times.optimize += time.lap();
  if (!candidate.registration.T_target_source.matrix().allFinite()) return;
  const FrameHealth health = assess_frame(candidate, true, params_.health, typical_inlier_ratio());
  if (health.verdict == FrameVerdict::kFailed) return;
  r.registration = std::move(candidate.registration);
  r.health = r.health.verdict == FrameVerdict::kFailed
                 ? FrameHealth{FrameVerdict::kRecovered, "from the feature-wise motion (" + r.health.reason + ")"}
             : health.verdict == FrameVerdict::kOk ? health
                                                   : FrameHealth{health.verdict, health.reason + ", from the feature-wise motion"};
}

double PointOdometry::typical_inlier_ratio() const {
  if (recent_inlier_ratios_.size() < 3) return 0.0;
  std::vector<double> v(recent_inlier_ratios_.begin(), recent_inlier_ratios_.end());
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

FrameResult PointOdometry::add_frame(const PointCloud& scan, double stamp) {
  check_consistent(scan, "scan");
  Stopwatch total;
  FrameResult r;
  r.index = trajectory_.size();
  r.stamp = stamp;
  const bool first = trajectory_.empty();
  const double period = first ? last_period_ : stamp - trajectory_.stamps.back();
  // The instants the deskew tables span: none without deskew or when no point time is usable.
  const std::optional<DeskewWindow> window =
      params_.deskew ? deskew_window(scan, last_period_, host_threads_) : std::nullopt;
  const bool deskewing = window && !first;
  // The tracked instant.
  const double middle = window ? sweep_middle(*window) : 0.0;

  // preprocess, features, optimize: the frame step, against the previous frame or the local map.
  const int steps = first ? 1 : periods_since_last_frame(period, last_period_);
  // Constant velocity over the periods; the first frame's pose and velocity are the identity.
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  for (int k = 0; k < steps; ++k) motion = motion * velocity_;
  Eigen::Isometry3d prediction = T_world_last_ * motion;
  Stopwatch deskew_time;
  // The sweep goes to the backend with its point times and is deskewed there; its downsampled cloud keeps each
  // voxel's mean time, by which it is deskewed again when it becomes a target. The first sweep goes in as
  // measured: there is no motion yet.
  std::unique_ptr<BackendCloud> sweep = window ? backend_.upload_sweep(scan) : nullptr;
  if (deskewing) sweep = backend_.deskew(*sweep, deskew_table(*window, velocity_, last_period_, middle, host_threads_));
  const double deskew_ms = deskew_time.lap();
  const BackendTarget* target = first ? nullptr : target_.get();
  const Eigen::Isometry3d guess = T_world_target_.inverse() * prediction;
  FrameOutcome frame = sweep ? step_.run(*sweep, target, guess) : step_.run(scan, target, guess);
  r.raw_points = frame.raw_points;
  r.points = frame.points;
  r.times = frame.times;
  r.times.preprocess += deskew_ms;
  // The motion is committed only once the frame is through, so a scan that throws leaves the odometry as it was.
  Eigen::Isometry3d T_world_frame = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d velocity = velocity_;
  double motion_period = last_period_;
  bool keep_out = false;  // the frame enters no target or map
  if (!first) {
    r.registration = frame.registration;
    if (!r.registration.T_target_source.matrix().allFinite()) {
      r.registration.T_target_source = T_world_target_.inverse() * prediction;
      r.registration.converged = false;
      r.registration.stop = "non-finite pose";
    }
    r.health = assess_frame(r, true, params_.health, typical_inlier_ratio());
    if (r.health.verdict != FrameVerdict::kOk && coarse_) refine_coarse(r, scan, *frame.cloud, motion, prediction);
    if (r.health.verdict == FrameVerdict::kFailed && params_.recovery.enabled) recover(r, *frame.cloud, motion);
    if (r.health.verdict == FrameVerdict::kFailed) {
      // Neither the pose nor the motion of a lost frame is trusted: it keeps the prediction, the motion model
      // keeps the last good velocity, and the frame enters no target or map, unless the track is lost.
      T_world_frame = prediction;
      r.health.reason += "; kept the prediction";
      keep_out = ++failed_in_a_row_ < kRestartAfterFailures;
      if (!keep_out) {
        r.health.reason += "; the track restarts from it";
        restart_ = true;
        failed_in_a_row_ = 0;
      }
    } else {
      failed_in_a_row_ = 0;
      recent_inlier_ratios_.push_back(double(r.registration.inliers) / double(std::max<std::size_t>(r.points, 1)));
      if (recent_inlier_ratios_.size() > kRecentFrames) recent_inlier_ratios_.pop_front();
      T_world_frame = T_world_target_ * r.registration.T_target_source;
      velocity = T_world_last_.inverse() * T_world_frame;
      if (steps > 1) velocity = se3_exp(se3_log(velocity) / double(steps));
      if (period > 0.0) motion_period = period / steps;
    }
  } else {
    r.health = {FrameVerdict::kOk, "first frame"};
  }
  // The first frame's stamp to its middle, from the first motion that passed; the written pose is at the stamp.
  const bool reports_from_first = !first && !reported_from_first_ && r.health.verdict != FrameVerdict::kFailed;
  const Eigen::Isometry3d T_report_track =
      reports_from_first ? motion_over(velocity, first_middle_, motion_period) : T_report_track_;
  r.T_world_frame = T_report_track * T_world_frame * motion_over(velocity, -middle, motion_period);
  auto commit_pose = [&] {
    T_world_last_ = T_world_frame;
    T_report_track_ = T_report_track;
    reported_from_first_ = reported_from_first_ || reports_from_first;
    if (first) first_middle_ = middle;
    if (coarse_) coarse_->advance(scan);
  };
  if (keep_out) {
    commit_pose();
    r.times.total = total.lap();
    trajectory_.push_back(stamp, r.T_world_frame);
    return r;
  }

  // map and mapping
  Stopwatch stage;
  const bool becomes_target = !params_.scan_to_model || restart_ || is_new_keyframe(T_world_frame);
  std::unique_ptr<BackendCloud> cloud = std::move(frame.cloud);
  if (deskewing && becomes_target) {
    // The scan was undistorted with the previous frame's motion; before it becomes a target or a keyframe,
    // undistort it again with its own, just estimated. Otherwise each target carries the last estimate's error
    // and the next registration inherits it (scan-to-scan on the canyon drive: RPE 26 mm against 12 mm).
    cloud = backend_.deskew(
        *cloud, redeskew_table(*window, velocity_, last_period_, velocity, motion_period, middle, host_threads_));
  }
  commit_pose();
  velocity_ = velocity;
  last_period_ = motion_period;
  if (params_.scan_to_model) {
    if (first) first_window_ = window;
    if (restart_) {
      keyframes_.clear();
      first_window_.reset();
    }
    if (!first && first_window_) {
      // The first keyframe went in as measured, distorted by the motion that only now has an estimate: the
      // frames registered to it (all of them, on a 10 Hz drive, until it leaves the window) would inherit the
      // distortion, and each keyframe after them the error.
      if (keyframes_.size() == 1) {
        Keyframe& kf = keyframes_.front();
        kf.cloud = backend_.deskew(*kf.cloud, deskew_table(*first_window_, velocity, motion_period, first_middle_,
                                                           host_threads_));
        if (!becomes_target) rebuild_local_map();
      }
      first_window_.reset();
    }
    r.times.map = stage.lap();
    if (becomes_target) {
      keyframes_.push_back({std::move(cloud), T_world_frame});
      while (int(keyframes_.size()) > params_.keyframes.window) keyframes_.pop_front();
      rebuild_local_map();
      r.keyframe = true;
    }
    r.times.mapping = stage.lap();
  } else {
    target_ = step_.target(*cloud);
    T_world_target_ = T_world_frame;
    previous_ = std::move(cloud);
    recovery_.set_target({{previous_.get(), to_rigidf(Eigen::Isometry3d::Identity())}});
    r.times.map = stage.lap();
    r.keyframe = true;
  }
  restart_ = false;
  r.times.total = total.lap();
  trajectory_.push_back(stamp, r.T_world_frame);
  return r;
}

}  // namespace canyon
