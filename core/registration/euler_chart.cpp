#include "core/registration/euler_chart.hpp"

#include <algorithm>
#include <cmath>

namespace canyon {
namespace {

Mat3<double> to_mat3(const Eigen::Matrix3d& M) {
  Mat3<double> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.m[3 * i + j] = M(i, j);
  return out;
}

}  // namespace

Vector6d euler_coordinates(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  // R = Rx(a) Ry(b) Rz(c): R(0,2) = sin b, R(1,2) = -sin a cos b, R(2,2) = cos a cos b, R(0,1) = -cos b sin c,
  // R(0,0) = cos b cos c.
  Vector6d p;
  p[0] = std::atan2(-R(1, 2), R(2, 2));
  p[1] = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  p[2] = std::atan2(-R(0, 1), R(0, 0));
  p.tail<3>() = T.translation();
  return p;
}

Eigen::Isometry3d euler_pose(const Vector6d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(p[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(p[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p[2], Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  T.translation() = p.tail<3>();
  return T;
}

EulerDerivatives euler_derivatives(const Vector6d& p) {
  // d/da Rx(a) = Gx Rx(a) with Gx the generator of rotations about x (likewise y, z), so every derivative of
  // Rx Ry Rz is the product with the generators inserted after the factor they differentiate.
  const Eigen::Matrix3d Gx = skew(Eigen::Vector3d::UnitX()), Gy = skew(Eigen::Vector3d::UnitY()),
                        Gz = skew(Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(p[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(p[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(p[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EulerDerivatives d;
  d.first[0] = to_mat3(Gx * Rx * Ry * Rz);
  d.first[1] = to_mat3(Rx * Gy * Ry * Rz);
  d.first[2] = to_mat3(Rx * Ry * Rz * Gz);
  d.second[0] = to_mat3(Gx * Gx * Rx * Ry * Rz);
  d.second[1] = to_mat3(Gx * Rx * Gy * Ry * Rz);
  d.second[2] = to_mat3(Gx * Rx * Ry * Rz * Gz);
  d.second[3] = to_mat3(Rx * Gy * Gy * Ry * Rz);
  d.second[4] = to_mat3(Rx * Gy * Ry * Rz * Gz);
  d.second[5] = to_mat3(Rx * Ry * Rz * Gz * Gz);
  return d;
}

}  // namespace canyon
