#include "core/odometry/register_scans.hpp"

#include "core/odometry/feature_motion.hpp"
#include "core/odometry/feature_odometry.hpp"
#include "core/odometry/frame_step.hpp"
#include "core/registration/methods.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

template <typename Step>
auto about(const std::string& name, Step step) {
  try {
    return step();
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

}  // namespace

RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params,
                                  const std::string& target_name, const std::string& source_name) {
  if (!is_point_wise(find_method(params.method))) {
    // A feature-wise method registers a pair as its odometry does two frames: scan-to-scan, then mapping
    // against the map of the first. Two scans need not be consecutive sweeps, so no sweep motion is
    // assumed: both are taken as rigid. The second scan is stamped a second later, beyond every variant's
    // mapping cadence (LeGO-LOAM's 0.3 s), so that it is mapped against the first.
    OdometryParams rigid = params;
    rigid.loam.deskew = false;
    validate(rigid);
    FeatureOdometry odometry(backend, rigid);
    odometry.set_initial_motion(initial_guess);
    about(target_name, [&] { return odometry.add_frame(target, 0.0); });
    const FrameResult second = about(source_name, [&] { return odometry.add_frame(source, 1.0); });
    RegistrationResult result = second.registration;
    result.T_target_source = second.T_world_frame;
    return result;
  }
  const FrameStep step(backend, params);
  const FrameOutcome t = about(target_name, [&] { return step.run(target, nullptr, Eigen::Isometry3d::Identity()); });
  const auto target_structure = step.target(*t.cloud);
  Eigen::Isometry3d guess = initial_guess;
  const Method& method = find_method(params.method);
  if (!method.coarse.empty()) {
    // hybrid: a pair has no motion to predict from, so the point-wise registration starts where the
    // feature-wise one ends.
    FeatureMotion coarse(backend, method.coarse, params.loam);
    coarse.advance(target);
    const MotionEstimate motion = coarse.estimate(source, initial_guess);
    if (motion.matched) guess = motion.motion;
  }
  return about(source_name, [&] { return step.run(source, target_structure.get(), guess).registration; });
}

}  // namespace canyon
