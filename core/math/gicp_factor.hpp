#pragma once
// The distribution-to-distribution residual of G-ICP (Segal et al. 2009, Eq. 2) and VGICP (Koide et al.
// 2021, Eq. 5): r = mu_t - T p_s with the fused covariance C_t + R C_s R^T, and point-to-point ICP. The pose update is applied on the
// right, T <- T exp(dx) with dx = (omega, v), so dr/domega = R [p_s]x and dr/dv = -R.
#include "core/math/linear_system.hpp"
#include "core/math/rigid.hpp"
#include "core/math/robust_kernel.hpp"

namespace canyon {

// Adds w * J^T Omega J, w * J^T Omega r and rho(r^T Omega r) of the residual r = target - T p to acc.
CANYON_HD void accumulate_weighted_residual(const Rigidf& T, Vec3f p, Vec3f r, const Sym3f& omega,
                                            const RobustKernel& kernel, LinearSystem6& acc) {
  const Vec3f omega_r = mul(omega, r);
  const float e2 = dot(r, omega_r);
  const float w = robust_weight(kernel, e2);

  // J = [R [p]x | -R].
  const Mat3<float>& R = T.R;
  float J[3][6];
#pragma unroll
  for (int i = 0; i < 3; ++i) {
    const float r0 = R.m[3 * i], r1 = R.m[3 * i + 1], r2 = R.m[3 * i + 2];
    // Row i of R * skew(p), skew(p) = [[0,-pz,py],[pz,0,-px],[-py,px,0]].
    J[i][0] = r1 * p.z - r2 * p.y;
    J[i][1] = r2 * p.x - r0 * p.z;
    J[i][2] = r0 * p.y - r1 * p.x;
    J[i][3] = -r0;
    J[i][4] = -r1;
    J[i][5] = -r2;
  }
  // A = Omega J (3x6).
  float A[3][6];
#pragma unroll
  for (int j = 0; j < 6; ++j) {
    const Vec3f col = mul(omega, Vec3f{J[0][j], J[1][j], J[2][j]});
    A[0][j] = col.x;
    A[1][j] = col.y;
    A[2][j] = col.z;
  }
  int idx = 0;
#pragma unroll
  for (int a = 0; a < 6; ++a) {
#pragma unroll
    for (int c = a; c < 6; ++c) {
      acc.H[idx++] += double(w * (J[0][a] * A[0][c] + J[1][a] * A[1][c] + J[2][a] * A[2][c]));
    }
    acc.b[a] += double(w * (J[0][a] * omega_r.x + J[1][a] * omega_r.y + J[2][a] * omega_r.z));
  }
  acc.error += double(robust_cost(kernel, e2));
  acc.inliers += 1;
}

// G-ICP / VGICP: Omega = (C_t + R C_s R^T)^-1. Returns false (adding nothing) when the fused covariance is
// singular, which only a malformed covariance can cause.
CANYON_HD bool accumulate_gicp_factor(const Rigidf& T, Vec3f source_point, const Sym3f& source_cov,
                                      Vec3f target_mean, const Sym3f& target_cov, const RobustKernel& kernel,
                                      LinearSystem6& acc) {
  const Sym3f fused = target_cov + rotate(T.R, source_cov);
  Sym3f omega;
  if (!inverse(fused, omega)) return false;
  accumulate_weighted_residual(T, source_point, target_mean - apply(T, source_point), omega, kernel, acc);
  return true;
}

// Point-to-point ICP (Besl and McKay 1992): Omega = I.
CANYON_HD void accumulate_point_to_point_factor(const Rigidf& T, Vec3f source_point, Vec3f target_point,
                                                const RobustKernel& kernel, LinearSystem6& acc) {
  const Sym3f identity{1, 0, 0, 1, 0, 1};
  accumulate_weighted_residual(T, source_point, target_point - apply(T, source_point), identity, kernel, acc);
}

}  // namespace canyon
