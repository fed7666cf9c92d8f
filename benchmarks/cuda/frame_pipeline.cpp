#include "benchmarks/cuda/frame_pipeline.hpp"

#include "core/odometry/register_scans.hpp"
#include "core/odometry/stage_times.hpp"
#include "core/registration/methods.hpp"
#include "core/registration/solver.hpp"

namespace canyon::bench {

FramePipeline::FramePipeline(Backend& backend, const OdometryParams& params) : backend_(backend), params_(params) {}

FrameResult FramePipeline::add(const PointCloud& raw_scan) {
  const Method& method = find_method(params_.method);
  FrameResult out;
  Stopwatch clock;
  auto cloud = backend_.downsample(*backend_.upload(raw_scan), params_.downsample);
  if (method.needs_covariances) backend_.estimate_covariances(*cloud, params_.covariance);
  auto next = backend_.build_target({{cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}},
                                    TargetParams{method.target, params_.voxel_resolution});
  if (target_) {
    const RegistrationResult r = align(backend_, *target_, *cloud, Eigen::Isometry3d::Identity(),
                                       correspondence_params(params_), params_.solver);
    out.iterations = r.iterations;
    out.T_previous_frame = r.T_target_source;
  } else {
    next->size();  // the first frame has nothing to register to: wait for its target instead
  }
  out.milliseconds = clock.lap();
  target_ = std::move(next);
  return out;
}

}  // namespace canyon::bench
