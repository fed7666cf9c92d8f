#pragma once
// Eigen-decomposition of a symmetric 3x3 by cyclic Jacobi rotations: branch-light, fixed work, the same on
// host and device, and accurate for the nearly planar scatter matrices LiDAR neighbourhoods produce.
#include <math.h>

#include "core/math/vec.hpp"

namespace canyon {

// Eigenvalues ascending in w; column j of V (row-major, V.m[3*i + j]) is the eigenvector of w[j].
CANYON_HD void eigen_sym3(const Sym3d& S, double w[3], Mat3<double>& V) {
  double a[3][3] = {{S.xx, S.xy, S.xz}, {S.xy, S.yy, S.yz}, {S.xz, S.yz, S.zz}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 12; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diag || off == 0.0) break;
#pragma unroll
    for (int pq = 0; pq < 3; ++pq) {
      const int p = pq == 2 ? 1 : 0;
      const int q = pq == 0 ? 1 : 2;
      if (a[p][q] == 0.0) continue;
      const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
      const double t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
      const double c = 1.0 / sqrt(t * t + 1.0);
      const double s = t * c;
#pragma unroll
      for (int k = 0; k < 3; ++k) {
        const double akp = a[k][p], akq = a[k][q];
        a[k][p] = c * akp - s * akq;
        a[k][q] = s * akp + c * akq;
      }
#pragma unroll
      for (int k = 0; k < 3; ++k) {
        const double apk = a[p][k], aqk = a[q][k];
        a[p][k] = c * apk - s * aqk;
        a[q][k] = s * apk + c * aqk;
      }
#pragma unroll
      for (int k = 0; k < 3; ++k) {
        const double vkp = v[k][p], vkq = v[k][q];
        v[k][p] = c * vkp - s * vkq;
        v[k][q] = s * vkp + c * vkq;
      }
    }
  }
  int order[3] = {0, 1, 2};
  const double d[3] = {a[0][0], a[1][1], a[2][2]};
  if (d[order[0]] > d[order[1]]) { const int tmp = order[0]; order[0] = order[1]; order[1] = tmp; }
  if (d[order[1]] > d[order[2]]) { const int tmp = order[1]; order[1] = order[2]; order[2] = tmp; }
  if (d[order[0]] > d[order[1]]) { const int tmp = order[0]; order[0] = order[1]; order[1] = tmp; }
#pragma unroll
  for (int j = 0; j < 3; ++j) {
    w[j] = d[order[j]];
#pragma unroll
    for (int i = 0; i < 3; ++i) V.m[3 * i + j] = v[i][order[j]];
  }
}

// V diag(e) V^T: a symmetric matrix from eigenvectors (the columns of V, as eigen_sym3 returns them) and
// eigenvalues.
CANYON_HD Sym3d from_eigen(const Mat3<double>& V, const double e[3]) {
  Sym3d out{0, 0, 0, 0, 0, 0};
#pragma unroll
  for (int j = 0; j < 3; ++j) {
    const double x = V.m[j], y = V.m[3 + j], z = V.m[6 + j];
    out.xx += e[j] * x * x;
    out.xy += e[j] * x * y;
    out.xz += e[j] * x * z;
    out.yy += e[j] * y * y;
    out.yz += e[j] * y * z;
    out.zz += e[j] * z * z;
  }
  return out;
}

}  // namespace canyon
