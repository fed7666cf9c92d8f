#pragma once
// The NDT score of Magnusson's thesis (2009, Sec. 6.2) as PCL 1.13 evaluates it: each source point x, moved
// by the pose p, scores -d1 exp(-d2/2 x'^T C^-1 x') against every target voxel found for it, x' = T(p) x - mu.
// The pose is p = (roll, pitch, yaw, tx, ty, tz) with T(p) = Trans(t) Rx(roll) Ry(pitch) Rz(yaw), PCL's chart;
// the gradient and the full Hessian of the score (Eq. 6.12, 6.13) come from the first and second derivatives
// of R(roll, pitch, yaw), which the solver computes once per pose (EulerDerivatives) and every point shares.
//
// Accumulated as a cost to minimise, like every factor: error -= score, b -= gradient, H -= Hessian, so the
// Newton step solves H dx = -b as Gauss-Newton does. Tangent order (rotation, translation) as elsewhere.
#include <math.h>

#include "core/math/linear_system.hpp"
#include "core/math/rigid.hpp"

namespace canyon {

// d1 and d2 of Magnusson's Eq. 6.8: the Gaussian-plus-uniform mixture fitted by a single Gaussian.
struct NdtScoreConstants {
  double d1 = 0.0;  // negative
  double d2 = 0.0;
};

// outlier_ratio is PCL's (0.55 by default); c2 spreads it uniformly over one voxel of `resolution`.
inline NdtScoreConstants ndt_score_constants(double outlier_ratio, double resolution) {
  const double c1 = 10.0 * (1.0 - outlier_ratio);
  const double c2 = outlier_ratio / (resolution * resolution * resolution);
  const double d3 = -log(c2);
  NdtScoreConstants c;
  c.d1 = -log(c1 + c2) - d3;
  c.d2 = -2.0 * log((-log(c1 * exp(-0.5) + c2) - d3) / c.d1);
  return c;
}

// dR/d(angle k) for k = roll, pitch, yaw, and the second derivatives in the order
// (roll roll, roll pitch, roll yaw, pitch pitch, pitch yaw, yaw yaw).
struct EulerDerivatives {
  Mat3<double> first[3];
  Mat3<double> second[6];
};

// Index into EulerDerivatives::second of the angles (i, j), i <= j < 3.
CANYON_HD int euler_second_index(int i, int j) { return i == 0 ? j : (i == 1 ? 2 + j : 5); }

// What a source point contributes to every voxel it pairs with: J's angle columns dR/dk x and, for the
// Hessian, the second derivatives d2R/dk dl x. Computed once per point, shared by its voxels.
struct NdtPointDerivatives {
  Vec3d J[3];
  Vec3d H[6];  // in EulerDerivatives::second's order
};

CANYON_HD NdtPointDerivatives ndt_point_derivatives(const EulerDerivatives& dR, Vec3f source_point,
                                                    bool with_hessian) {
  const Vec3d x = cast_v3<double>(source_point);
  NdtPointDerivatives d;
#pragma unroll
  for (int k = 0; k < 3; ++k) d.J[k] = mul(dR.first[k], x);
#pragma unroll
  for (int k = 0; k < 6; ++k) d.H[k] = with_hessian ? mul(dR.second[k], x) : Vec3d{0, 0, 0};
  return d;
}

// Adds one (point, voxel) term. `moved` is T(p) x in float, as PCL moves the source cloud in float; the rest
// runs in double, as PCL's does. J = [dR/dk x | I], so the translation columns reduce to C^-1's entries.
// Without the Hessian (the line search's trials) only the error and b are summed. Returns false (adding
// nothing) where PCL's guard rejects the term: a weight d2 exp(...) outside [0, 1] or NaN.
CANYON_HD bool accumulate_ndt_factor(Vec3f moved, const NdtPointDerivatives& d, Vec3f voxel_mean,
                                     const Sym3f& voxel_inverse_covariance, const NdtScoreConstants& c,
                                     bool with_hessian, LinearSystem6& acc) {
  const Vec3d xt = cast_v3<double>(moved) - cast_v3<double>(voxel_mean);
  const Sym3d ci = cast_sym<double>(voxel_inverse_covariance);
  const Vec3d ci_xt = mul(ci, xt);
  const double e = exp(-0.5 * c.d2 * dot(xt, ci_xt));
  const double weight = c.d2 * e;
  if (!(weight >= 0.0 && weight <= 1.0)) return false;
  const double w = c.d1 * weight;

  // g_i = x'^T C^-1 J_i: the angle columns, then C^-1 x' itself for the translation.
  const double g[6] = {dot(ci_xt, d.J[0]), dot(ci_xt, d.J[1]), dot(ci_xt, d.J[2]), ci_xt.x, ci_xt.y, ci_xt.z};
#pragma unroll
  for (int i = 0; i < 6; ++i) acc.b[i] -= w * g[i];
  acc.error += c.d1 * e;
  acc.inliers += 1;
  if (!with_hessian) return true;

  // H_ij = w (-d2 g_i g_j + J_j^T C^-1 J_i + x'^T C^-1 d2(T x)/di dj); the last term lives in the angle block.
  const Vec3d ci_J[3] = {mul(ci, d.J[0]), mul(ci, d.J[1]), mul(ci, d.J[2])};
  const double ci_m[3][3] = {{ci.xx, ci.xy, ci.xz}, {ci.xy, ci.yy, ci.yz}, {ci.xz, ci.yz, ci.zz}};
  int idx = 0;
#pragma unroll
  for (int i = 0; i < 6; ++i) {
#pragma unroll
    for (int j = i; j < 6; ++j) {
      double h = -c.d2 * g[i] * g[j];
      if (j < 3) {
        h += dot(d.J[j], ci_J[i]) + dot(ci_xt, d.H[euler_second_index(i, j)]);
      } else if (i < 3) {
        const Vec3d& v = ci_J[i];
        h += j == 3 ? v.x : (j == 4 ? v.y : v.z);
      } else {
        h += ci_m[i - 3][j - 3];
      }
      acc.H[idx++] -= w * h;
    }
  }
  return true;
}

}  // namespace canyon
