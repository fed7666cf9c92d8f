#pragma once
// A second chance for a point-wise frame whose registration failed its health check (issue 12). Large
// rotations between frames (a hand-held sensor, 2 Hz keyframes) put the prediction outside the method's
// basin. The frame is registered again from several initial hypotheses; each is first aligned coarse to
// fine on Gaussian voxel maps of a few metres (VGICP's basin grows with the voxel), then by the method
// itself, from the hypothesis whose coarse alignment matched the largest share of the frame first.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/odometry/frame_step.hpp"
#include "core/odometry/params.hpp"

namespace canyon {

// An initial guess of T_target_frame and where it comes from ("zero motion", "prediction", "yaw +30").
struct Hypothesis {
  Eigen::Isometry3d T_target_frame;
  std::string name;
};

// Zero motion, the prediction, and the prediction's travel at yaw 0, at each of params.yaw_offsets_deg, and
// rolled and pitched by each of params.tilt_offsets_deg (a hand-held sensor tips as much as it turns).
// The travel keeps its direction in the world: it is the motion's translation with the motion's own turn
// undone, since a shaken sensor turns while the vehicle carrying it does not (a vehicle that turns is the
// prediction's case). T_target_last: the last frame's pose in the target's frame; motion: the predicted
// motion from the last frame to this one.
std::vector<Hypothesis> recovery_hypotheses(const Eigen::Isometry3d& T_target_last, const Eigen::Isometry3d& motion,
                                            const RecoveryParams& params);

// A converged registration before one that did not, then more matched points, then the smaller error.
bool better_registration(const RegistrationResult& a, const RegistrationResult& b);

struct RecoveryOutcome {
  RegistrationResult registration;  // the winner's, by the method itself
  std::string hypothesis;           // the winner's name
  int tried = 0;                    // hypotheses the method ran from
  bool accepted = false;            // `accept` took the registration
};

class Recovery {
 public:
  Recovery(Backend& backend, const OdometryParams& params);

  // The target changed: its coarse voxel maps are rebuilt from `parts` when a frame next needs them, so that
  // frames that pass their health check pay nothing.
  void set_target(std::vector<TargetPart> parts);

  // A registration of `cloud` (the frame step's, with covariances when the method uses them) to `fine_target`:
  // the first that `accept` takes, trying the hypotheses in the order of their coarse alignment's share of
  // matched points, or the best of all when it takes none.
  RecoveryOutcome run(const FrameStep& step, const BackendTarget& fine_target, const BackendCloud& cloud,
                      const std::vector<Hypothesis>& hypotheses,
                      const std::function<bool(const RegistrationResult&)>& accept);

 private:
  static constexpr std::size_t kLevels = 2;  // voxel maps of 2 * coarse_leaf, then coarse_leaf
  struct Level {
    float source_leaf = 0.0f;
    std::unique_ptr<BackendTarget> target;  // null when no part kept enough points
  };
  // A target part at each level's leaf, made when a level is first built.
  struct CoarsePart {
    const BackendCloud* cloud = nullptr;
    std::array<std::unique_ptr<BackendCloud>, kLevels> levels;  // null: too few points at that leaf
    std::array<bool, kLevels> made{};
  };

  std::unique_ptr<BackendCloud> coarse_cloud(const BackendCloud& cloud, float leaf);
  Level build_level(std::size_t l, float source_leaf);

  Backend& backend_;
  OdometryParams params_;
  RegistrationParams coarse_;
  std::vector<TargetPart> parts_;
  std::vector<CoarsePart> coarse_parts_;  // one per part
  std::vector<Level> levels_;             // coarsest first; empty until a frame needs them
};

}  // namespace canyon
