#pragma once
// Eigen-decomposition of a symmetric 3x3 by cyclic Jacobi rotations: branch-light, fixed work, the same on
// host and device, and accurate for the nearly planar scatter matrices LiDAR neighbourhoods produce. And the
// eigenvector of the smallest eigenvalue alone (a surface normal), at a third of the cost. Both use only
// + - * / and sqrt, which round the same on host and device, so both backends get the same bits.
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

// The unit eigenvector of the smallest eigenvalue of a positive semi-definite S (up to rounding). The
// eigenvalue comes from Newton's method on the characteristic polynomial det(S - x I), started at 0: below the
// smallest root the polynomial is convex and decreasing, so the iterates climb to it monotonically, in 2-4 steps
// for a surface patch. The vector is then the largest cross product of two rows of S - x I. Where the smallest
// eigenvalue is double (a line of points) any vector of its plane is an answer: one at right angles to the
// largest row. A zero S gives (1, 0, 0), as eigen_sym3 does, and a non-finite one a non-finite vector.
CANYON_HD Vec3d smallest_eigenvector(const Sym3d& S) {
  if (!isfinite(S.xx + S.xy + S.xz + S.yy + S.yz + S.zz)) return {NAN, NAN, NAN};
  const double scale = fmax(fmax(fmax(fabs(S.xx), fabs(S.yy)), fmax(fabs(S.zz), fabs(S.xy))), fmax(fabs(S.xz), fabs(S.yz)));
  if (scale == 0.0) return {1, 0, 0};
  // Entries of at most 1 in magnitude, so the products below neither overflow nor underflow.
  const double inv = 1.0 / scale;
  const double a = S.xx * inv, b = S.xy * inv, c = S.xz * inv, d = S.yy * inv, e = S.yz * inv, f = S.zz * inv;
  // det(S - x I) = c0 - c1 x + c2 x^2 - x^3.
  const double c2 = a + d + f;
  const double c1 = (a * d - b * b) + (a * f - c * c) + (d * f - e * e);
  const double c0 = a * (d * f - e * e) - b * (b * f - e * c) + c * (b * e - d * c);
  double x = 0.0;
  for (int step = 0; step < 32; ++step) {
    const double p = c0 - x * (c1 - x * (c2 - x));
    const double slope = -c1 + x * (2.0 * c2 - 3.0 * x);
    if (!(slope < 0.0)) break;
    const double next = x - p / slope;
    if (next == x) break;
    x = next;
  }
  const Vec3d r0{a - x, b, c}, r1{b, d - x, e}, r2{c, e, f - x};
  const Vec3d c01 = cross(r0, r1), c02 = cross(r0, r2), c12 = cross(r1, r2);
  Vec3d best = c01;
  double best_norm = squared_norm(c01);
  if (squared_norm(c02) > best_norm) best = c02, best_norm = squared_norm(c02);
  if (squared_norm(c12) > best_norm) best = c12, best_norm = squared_norm(c12);
  // The rows span one line at most: the eigenvalue is double (or all three are equal).
  if (!(best_norm > 1e-24)) {
    Vec3d row = r0;
    if (squared_norm(r1) > squared_norm(row)) row = r1;
    if (squared_norm(r2) > squared_norm(row)) row = r2;
    if (!(squared_norm(row) > 1e-24)) return {1, 0, 0};
    // Crossed with the axis it leans on least, which is far from parallel to it.
    const double ax = fabs(row.x), ay = fabs(row.y), az = fabs(row.z);
    const Vec3d axis = ax <= ay && ax <= az ? Vec3d{1, 0, 0} : (ay <= az ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1});
    best = cross(row, axis);
    best_norm = squared_norm(best);
  }
  return (1.0 / sqrt(best_norm)) * best;
}

}  // namespace canyon
