#include "core/odometry/register_scans.hpp"

#include "core/odometry/frame_step.hpp"

namespace canyon {

RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params) {
  const FrameStep step(backend, params);
  const FrameOutcome t = step.run(target, nullptr, Eigen::Isometry3d::Identity());
  const auto target_structure = step.target(*t.cloud);
  return step.run(source, target_structure.get(), initial_guess).registration;
}

}  // namespace canyon
