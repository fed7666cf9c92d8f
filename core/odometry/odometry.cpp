#include "core/odometry/odometry.hpp"

#include "core/odometry/feature_odometry.hpp"
#include "core/odometry/point_odometry.hpp"
#include "core/registration/methods.hpp"

namespace canyon {

Odometry::Odometry(Backend& backend, const OdometryParams& params) : params_(params) {
  validate(params_);
  if (find_method(params_.method).family == MethodFamily::kFeatureWise) {
    pipeline_ = std::make_unique<FeatureOdometry>(backend, params_);
  } else {
    pipeline_ = std::make_unique<PointOdometry>(backend, params_);
  }
}

FrameResult Odometry::add_frame(const PointCloud& scan, double stamp) { return pipeline_->add_frame(scan, stamp); }

}  // namespace canyon
