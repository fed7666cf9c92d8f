#pragma once
// The work of one frame, written once: odometry, `canyon register` and every benchmark call it, so what a
// benchmark times is what the odometry runs.
//   preprocess: upload (and deskew, by the odometry), range filter, voxel downsampling;
//   features:   per-point covariances when the method needs them;
//   optimize:   registration against the target from the guess (skipped when there is no target yet).
// The target for the next frame (`map`) is built by target(); the keyframe policy stays with the caller.
#include <memory>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/odometry/params.hpp"
#include "core/odometry/stage_times.hpp"
#include "core/registration/methods.hpp"
#include "core/registration/result.hpp"

namespace canyon {

struct FrameOutcome {
  std::unique_ptr<BackendCloud> cloud;  // downsampled, with covariances when the method needs them
  RegistrationResult registration;      // empty when there was no target
  StageTimes times;                     // preprocess, features and optimize
  std::size_t raw_points = 0;
  std::size_t points = 0;
};

class FrameStep {
 public:
  // Throws InputError for invalid parameters or an unknown method. The backend must outlive the step.
  FrameStep(Backend& backend, const OdometryParams& params);

  // Throws InputError when the scan is too small for the method after downsampling.
  FrameOutcome run(const PointCloud& scan, const BackendTarget* target, const Eigen::Isometry3d& guess) const;
  // The same for a scan already in the backend (a deskewed sweep): preprocess starts at the range filter.
  FrameOutcome run(const BackendCloud& scan, const BackendTarget* target, const Eigen::Isometry3d& guess) const;
  // The optimize stage alone: `cloud` (from run) registered to `target` from `guess`.
  RegistrationResult align(const BackendTarget& target, const BackendCloud& cloud, const Eigen::Isometry3d& guess) const;
  // The same from a recovery hypothesis rather than the motion model's prediction: no solution remapping, since a
  // hypothesis is not a pose to hold where the scene says little.
  RegistrationResult align_from_hypothesis(const BackendTarget& target, const BackendCloud& cloud,
                                           const Eigen::Isometry3d& hypothesis) const;
  std::unique_ptr<BackendTarget> target(const std::vector<TargetPart>& parts) const;
  std::unique_ptr<BackendTarget> target(const BackendCloud& cloud) const;

  const Method& method() const { return method_; }
  const RegistrationParams& registration() const { return registration_; }

 private:
  Backend& backend_;
  OdometryParams params_;
  const Method& method_;
  RegistrationParams registration_;
  TargetParams target_params_;
};

// The registration settings of params' method: solver, factor, search and the NDT score constants.
RegistrationParams registration_params(const OdometryParams& params);

}  // namespace canyon
