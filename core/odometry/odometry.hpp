#pragma once
// Frame in, pose out: the odometry of any registered method. Point-wise methods run PointOdometry
// (core/odometry/point_odometry.hpp), the LOAM family FeatureOdometry (core/odometry/feature_odometry.hpp).
#include <memory>

#include "core/backend/backend.hpp"
#include "core/odometry/frame_result.hpp"
#include "core/odometry/odometry_pipeline.hpp"
#include "core/odometry/params.hpp"

namespace canyon {

class Odometry {
 public:
  // The backend must outlive the odometry. Throws InputError for invalid parameters.
  Odometry(Backend& backend, const OdometryParams& params);

  // Throws InputError when the scan cannot be used at all (too few points for a point-wise method, a
  // feature-wise method's start-up frames); the odometry is then unchanged, so the caller may skip the
  // scan and go on. A registration that fails or ends at a non-finite pose keeps the prediction.
  // The frame carries its health verdict (core/odometry/frame_health.hpp).
  FrameResult add_frame(const PointCloud& scan, double stamp);

  const Trajectory& trajectory() const { return pipeline_->trajectory(); }
  const OdometryParams& params() const { return params_; }

 private:
  OdometryParams params_;
  std::unique_ptr<OdometryPipeline> pipeline_;
};

}  // namespace canyon
