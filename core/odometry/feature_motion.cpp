#include "core/odometry/feature_motion.hpp"

#include "core/odometry/scan_to_scan.hpp"
#include "core/odometry/stage_times.hpp"
#include "core/types/error.hpp"

namespace canyon {

FeatureMotion::FeatureMotion(Backend& backend, const std::string& variant, const LoamParams& params)
    : backend_(backend), variant_(feature_variant(variant, params)) {}

MotionEstimate FeatureMotion::estimate(const PointCloud& scan, const Eigen::Isometry3d& guess) {
  MotionEstimate out;
  out.motion = guess;
  Stopwatch stage;
  features::FeatureSet f;
  try {
    const features::ScanLines lines = features::make_scan_lines(scan, variant_.lines, backend_.host_threads());
    f = features::extract_features(lines, variant_.extraction, nullptr, backend_.host_threads());
  } catch (const InputError& e) {
    out.stop = std::string("no features: ") + e.what();
    next_corners_.reset();
    next_surfaces_.reset();
    out.features_ms = stage.lap();
    return out;
  }
  make_rigid(f.sharp);
  make_rigid(f.flat);
  out.features_ms = stage.lap();
  if (!last_corners_) {
    out.stop = "no last scan";
  } else {
    const RegistrationResult r = match_last_frame(backend_, variant_, f, *last_corners_, *last_surfaces_, guess);
    out.matched = r.converged;
    out.motion = r.converged ? r.T_target_source : guess;
    out.stop = r.stop;
  }
  next_corners_ = std::make_unique<features::ScanReference>(std::move(f.less_sharp), backend_.host_threads());
  next_surfaces_ = std::make_unique<features::ScanReference>(std::move(f.less_flat), backend_.host_threads());
  out.optimize_ms = stage.lap();
  return out;
}

void FeatureMotion::advance() {
  last_corners_ = std::move(next_corners_);
  last_surfaces_ = std::move(next_surfaces_);
}

}  // namespace canyon
