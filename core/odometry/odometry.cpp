#include "core/odometry/odometry.hpp"

#include "core/odometry/feature_odometry.hpp"
#include "core/odometry/frame_health.hpp"
#include "core/odometry/point_odometry.hpp"
#include "core/registration/methods.hpp"

namespace canyon {

Odometry::Odometry(Backend& backend, const OdometryParams& params) : params_(params) {
  validate(params_);
  point_wise_ = find_method(params_.method).family != MethodFamily::kFeatureWise;
  if (!point_wise_) {
    pipeline_ = std::make_unique<FeatureOdometry>(backend, params_);
  } else {
    pipeline_ = std::make_unique<PointOdometry>(backend, params_);
  }
}

FrameResult Odometry::add_frame(const PointCloud& scan, double stamp) {
  FrameResult frame = pipeline_->add_frame(scan, stamp);
  // PointOdometry judges its frames itself, as its recovery acts on the verdict.
  if (!point_wise_) frame.health = assess_frame(frame, false, params_.health);
  return frame;
}

}  // namespace canyon
