#include "core/odometry/feature_motion.hpp"

#include "core/odometry/scan_to_scan.hpp"
#include "core/odometry/stage_times.hpp"
#include "core/types/error.hpp"

namespace canyon {

FeatureMotion::FeatureMotion(Backend& backend, const std::string& variant, const LoamParams& params)
    : backend_(backend), variant_(feature_variant(variant, params)) {}

features::FeatureSet FeatureMotion::extract(const PointCloud& scan) const {
  const features::ScanLines lines = features::make_scan_lines(scan, variant_.lines, backend_.host_threads());
  features::FeatureSet f = features::extract_features(lines, variant_.extraction, nullptr, backend_.host_threads());
  make_rigid(f.sharp);
  make_rigid(f.flat);
  return f;
}

FeatureMotion::Reference FeatureMotion::reference_of(features::FeatureSet f) const {
  Reference r;
  r.corners = std::make_unique<features::ScanReference>(std::move(f.less_sharp), backend_.host_threads());
  r.surfaces = std::make_unique<features::ScanReference>(std::move(f.less_flat), backend_.host_threads());
  return r;
}

MotionEstimate FeatureMotion::estimate(const PointCloud& scan, const Eigen::Isometry3d& guess) {
  MotionEstimate out;
  out.motion = guess;
  Stopwatch stage;
  estimated_ = true;
  next_ = Reference();
  if (last_scan_pending_) {
    try {
      last_ = reference_of(extract(last_scan_));
    } catch (const InputError&) {
      last_ = Reference();
    }
    last_scan_pending_ = false;
  }
  features::FeatureSet f;
  try {
    f = extract(scan);
  } catch (const InputError& e) {
    out.stop = std::string("no features: ") + e.what();
    out.features_ms = stage.lap();
    return out;
  }
  out.features_ms = stage.lap();
  if (!last_.corners) {
    out.stop = "no last scan";
  } else {
    const RegistrationResult r = match_last_frame(backend_, variant_, f, *last_.corners, *last_.surfaces, guess);
    out.matched = r.converged;
    out.motion = r.converged ? r.T_target_source : guess;
    out.stop = r.stop;
  }
  next_ = reference_of(std::move(f));
  out.optimize_ms = stage.lap();
  return out;
}

void FeatureMotion::advance(const PointCloud& scan) {
  if (estimated_) {
    last_ = std::move(next_);
  } else {
    last_scan_ = scan;
    last_scan_pending_ = true;
    last_ = Reference();
  }
  next_ = Reference();
  estimated_ = false;
}

}  // namespace canyon
