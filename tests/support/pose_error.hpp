#pragma once
#include <random>

#include <Eigen/Geometry>
#include <cmath>

namespace canyon::test {

// Translation (m) and rotation (deg) of a^-1 b.
struct PoseError {
  double translation, rotation_deg;
};

inline PoseError pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Isometry3d d = a.inverse() * b;
  return {d.translation().norm(), Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI};
}

// A rotation of `deg` degrees about a random axis and a translation of `meters` in a random direction.
template <typename Rng>
Eigen::Isometry3d random_perturbation(Rng& rng, double meters, double deg) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(deg * M_PI / 180.0, axis).toRotationMatrix();
  T.translation() = meters * dir;
  return T;
}

}  // namespace canyon::test
