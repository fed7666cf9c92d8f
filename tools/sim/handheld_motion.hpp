#pragma once
// A shaky, hand-held sensor: the ego's pose turned by roll, pitch and yaw that each follow a sum of three
// sines (0.25, 0.6 and 1.4 Hz, phases from the seed). Peak rates reach 40-90 deg/s in yaw and 20-40 deg/s
// in roll and pitch, so that sweeps kept 0.5 s apart (10 Hz with --stride 5) differ by 20-50 degrees, the
// motion that breaks scan-to-scan registration (issue 12). Ground truth follows it exactly.
#include <array>
#include <cstdint>
#include <memory>

#include "tools/sim/ego_trajectory.hpp"

namespace canyon::sim {

class HandheldEgo : public EgoTrajectory {
 public:
  HandheldEgo(std::unique_ptr<EgoTrajectory> base, uint64_t key);
  Eigen::Isometry3d pose(double t) const override;
  // Roll, pitch and yaw of the shake at t, in radians (for tests).
  Eigen::Vector3d angles(double t) const;

 private:
  std::unique_ptr<EgoTrajectory> base_;
  std::array<std::array<double, 3>, 3> phase_;  // [axis][harmonic]
};

}  // namespace canyon::sim
