#include "core/eval/rotation_angle.hpp"

#include <cmath>

namespace canyon::eval {

double rotation_angle_of(const Eigen::Matrix3d& R) {
  // scipy's from_matrix: a quaternion from the largest of (R00, R11, R22, trace), then normalised.
  const double trace = R.trace();
  int choice = 3;
  double largest = trace;
  for (int i = 0; i < 3; ++i) {
    if (R(i, i) > largest) {
      largest = R(i, i);
      choice = i;
    }
  }
  double q[4];  // x, y, z, w
  if (choice == 3) {
    q[0] = R(2, 1) - R(1, 2);
    q[1] = R(0, 2) - R(2, 0);
    q[2] = R(1, 0) - R(0, 1);
    q[3] = 1.0 + trace;
  } else {
    const int i = choice;
    const int j = (i + 1) % 3;
    const int k = (j + 1) % 3;
    q[i] = 1.0 - trace + 2.0 * R(i, i);
    q[j] = R(j, i) + R(i, j);
    q[k] = R(k, i) + R(i, k);
    q[3] = R(k, j) - R(j, k);
  }
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double x = q[0] / norm, y = q[1] / norm, z = q[2] / norm, w = std::abs(q[3] / norm);
  // as_rotvec: angle = 2 atan2(|v|, w) with w >= 0.
  return 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), w);
}

}  // namespace canyon::eval
