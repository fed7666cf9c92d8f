#include "benchmarks/registration/frame_step.hpp"

#include "core/odometry/register_scans.hpp"
#include "core/registration/methods.hpp"
#include "core/registration/solver.hpp"

namespace canyon::bench {

std::unique_ptr<BackendTarget> prepare_target(Backend& backend, const PointCloud& raw_scan,
                                              const OdometryParams& params) {
  const PreparedScan t = prepare_scan(backend, raw_scan, params);
  return backend.build_target({{t.cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}},
                              TargetParams{find_method(params.method).target, params.voxel_resolution});
}

FrameStep run_frame_step(Backend& backend, const BackendTarget& target, const PointCloud& raw_scan,
                         const Eigen::Isometry3d& guess, const OdometryParams& params) {
  const Method& method = find_method(params.method);
  FrameStep out;
  Stopwatch total, stage;
  auto cloud = backend.downsample(*backend.upload(raw_scan), params.downsample);
  out.times.preprocess = stage.lap();
  if (method.needs_covariances) backend.estimate_covariances(*cloud, params.covariance);
  out.times.features = stage.lap();
  const RegistrationResult r = align(backend, target, *cloud, guess, correspondence_params(params), params.solver);
  out.times.optimize = stage.lap();
  const auto next = backend.build_target({{cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}},
                                         TargetParams{method.target, params.voxel_resolution});
  out.times.map = stage.lap();
  out.times.total = total.lap();
  out.T_target_source = r.T_target_source;
  out.iterations = r.iterations;
  return out;
}

}  // namespace canyon::bench
