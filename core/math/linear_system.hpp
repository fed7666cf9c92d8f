#pragma once
// The Gauss-Newton system H dx = -b of a 6-DoF pose, accumulated in double. H is stored as its upper
// triangle, row by row; the tangent order is (rotation, translation).
#include <stdint.h>

#include "core/math/host_device.hpp"

namespace canyon {

struct LinearSystem6 {
  double H[21];
  double b[6];
  double error;
  uint32_t inliers;
};

CANYON_HD int sym6_index(int row, int col) {
  // Upper-triangle index of (row, col) with row <= col.
  return row * 6 - (row * (row - 1)) / 2 + (col - row);
}

CANYON_HD void clear(LinearSystem6& s) {
  for (int i = 0; i < 21; ++i) s.H[i] = 0;
  for (int i = 0; i < 6; ++i) s.b[i] = 0;
  s.error = 0;
  s.inliers = 0;
}

CANYON_HD void add_to(LinearSystem6& acc, const LinearSystem6& x) {
  for (int i = 0; i < 21; ++i) acc.H[i] += x.H[i];
  for (int i = 0; i < 6; ++i) acc.b[i] += x.b[i];
  acc.error += x.error;
  acc.inliers += x.inliers;
}

}  // namespace canyon
