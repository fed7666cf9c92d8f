#include "tools/sim/handheld_motion.hpp"

#include <cmath>

#include "tools/sim/counter_rng.hpp"

namespace canyon::sim {
namespace {

constexpr double kFrequencyHz[3] = {0.25, 0.6, 1.4};
// Degrees per harmonic: roll and pitch, then yaw (a hand turns most about the vertical).
constexpr double kAmplitudeDeg[3][3] = {{8.0, 3.0, 1.5}, {8.0, 3.0, 1.5}, {24.0, 9.0, 3.0}};

}  // namespace

HandheldEgo::HandheldEgo(std::unique_ptr<EgoTrajectory> base, uint64_t key) : base_(std::move(base)) {
  for (int axis = 0; axis < 3; ++axis)
    for (int h = 0; h < 3; ++h) phase_[axis][h] = 2.0 * M_PI * unit_uniform(hash_key({key, uint64_t(3 * axis + h)}));
}

Eigen::Vector3d HandheldEgo::angles(double t) const {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (int axis = 0; axis < 3; ++axis)
    for (int h = 0; h < 3; ++h)
      a[axis] += kAmplitudeDeg[axis][h] * M_PI / 180.0 * std::sin(2.0 * M_PI * kFrequencyHz[h] * t + phase_[axis][h]);
  return a;
}

Eigen::Isometry3d HandheldEgo::pose(double t) const {
  const Eigen::Vector3d a = angles(t);
  Eigen::Isometry3d shake = Eigen::Isometry3d::Identity();
  shake.linear() = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  return base_->pose(t) * shake;
}

}  // namespace canyon::sim
