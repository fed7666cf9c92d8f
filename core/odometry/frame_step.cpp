#include "core/odometry/frame_step.hpp"

#include <algorithm>

#include "core/registration/solver.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

void require_points(const Method& method, const OdometryParams& params, std::size_t after, std::size_t before) {
  const std::size_t needed = std::max<std::size_t>(method.needs_covariances ? params.covariance.k : 0, 10);
  if (after < needed) {
    throw InputError("scan has " + std::to_string(after) + " points after range filter and downsampling (" +
                     std::to_string(before) + " before); " + method.name + " needs at least " +
                     std::to_string(needed));
  }
}

}  // namespace

RegistrationParams registration_params(const OdometryParams& params) {
  const Method& method = find_method(params.method);
  RegistrationParams r;
  r.solver = method.solver;
  r.gauss_newton = params.solver;
  r.ndt = params.ndt.solver;
  CorrespondenceParams& c = r.correspondence;
  c.factor = method.factor;
  c.max_distance = params.max_correspondence_distance;
  c.neighbor_voxels = params.neighbor_voxels;
  c.kernel = params.robust_kernel;
  c.ndt_search = params.ndt.search == "default" ? method.ndt_search : parse_ndt_search(params.ndt.search);
  c.ndt_constants = ndt_score_constants(params.ndt.solver.outlier_ratio, params.voxel_resolution);
  return r;
}

FrameStep::FrameStep(Backend& backend, const OdometryParams& params)
    : backend_(backend), params_(params), method_(find_method(params.method)) {
  validate(params_);
  if (!is_point_wise(method_)) {
    throw InputError(method_.name + " is feature-wise: it runs through FeatureOdometry, not the frame step");
  }
  registration_ = registration_params(params_);
  target_params_ = TargetParams{method_.target, params_.voxel_resolution, params_.ndt.voxels};
}

FrameOutcome FrameStep::run(const PointCloud& scan, const BackendTarget* target,
                            const Eigen::Isometry3d& guess) const {
  check_consistent(scan, "scan");
  Stopwatch upload;
  const std::unique_ptr<BackendCloud> raw = backend_.upload(scan);
  const double upload_ms = upload.lap();
  FrameOutcome out = run(*raw, target, guess);
  out.times.preprocess += upload_ms;
  return out;
}

FrameOutcome FrameStep::run(const BackendCloud& scan, const BackendTarget* target,
                            const Eigen::Isometry3d& guess) const {
  FrameOutcome out;
  Stopwatch stage;
  out.raw_points = scan.size();
  out.cloud = backend_.downsample(scan, params_.downsample);
  out.points = out.cloud->size();
  require_points(method_, params_, out.points, out.raw_points);
  out.times.preprocess = stage.lap();
  if (method_.needs_covariances) backend_.estimate_covariances(*out.cloud, params_.covariance);
  out.times.features = stage.lap();
  if (target) out.registration = align(*target, *out.cloud, guess);
  out.times.optimize = stage.lap();
  return out;
}

RegistrationResult FrameStep::align(const BackendTarget& target, const BackendCloud& cloud,
                                    const Eigen::Isometry3d& guess) const {
  return canyon::align(backend_, target, cloud, guess, registration_);
}

RegistrationResult FrameStep::align_from_hypothesis(const BackendTarget& target, const BackendCloud& cloud,
                                                    const Eigen::Isometry3d& hypothesis) const {
  RegistrationParams params = registration_;
  params.gauss_newton.degeneracy_ratio = 0.0;
  return canyon::align(backend_, target, cloud, hypothesis, params);
}

std::unique_ptr<BackendTarget> FrameStep::target(const std::vector<TargetPart>& parts) const {
  return backend_.build_target(parts, target_params_);
}

std::unique_ptr<BackendTarget> FrameStep::target(const BackendCloud& cloud) const {
  return target({{&cloud, to_rigidf(Eigen::Isometry3d::Identity())}});
}

}  // namespace canyon
