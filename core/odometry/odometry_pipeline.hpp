#pragma once
// What every odometry does with a frame; PointOdometry and FeatureOdometry implement it and Odometry
// picks one by the method's family.
#include "core/odometry/frame_result.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/trajectory.hpp"

namespace canyon {

class OdometryPipeline {
 public:
  virtual ~OdometryPipeline() = default;
  virtual FrameResult add_frame(const PointCloud& scan, double stamp) = 0;
  virtual const Trajectory& trajectory() const = 0;
};

}  // namespace canyon
