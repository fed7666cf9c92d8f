#pragma once
// Per-point covariance from its k nearest neighbours, and the regularisation G-ICP needs so that every
// covariance is a thin disc (Segal et al. 2009, Sec. III-B; small_gicp's PLANE mode).
#include "core/math/sym3_eigen.hpp"

namespace canyon {

enum class CovarianceRegularization : int {
  kPlane = 0,          // eigenvalues replaced by (1e-3, 1, 1): the surface is assumed locally flat
  kMinEigenvalue = 1,  // eigenvalues clamped to at least 1e-3 of the largest: keeps the shape, removes rank loss
  kNone = 2,           // the raw sample covariance
};

// Rebuild S with new eigenvalues according to the regularisation mode.
CANYON_HD Sym3f regularize_covariance(const Sym3d& S, CovarianceRegularization mode) {
  if (mode == CovarianceRegularization::kNone) return cast_sym<float>(S);
  if (mode == CovarianceRegularization::kPlane) {
    // n n^T 1e-3 + (I - n n^T): only the normal n is needed.
    const Vec3d n = smallest_eigenvector(S);
    const double k = 1.0 - 1e-3;
    return cast_sym<float>(Sym3d{1.0 - k * n.x * n.x, -k * n.x * n.y, -k * n.x * n.z, 1.0 - k * n.y * n.y,
                                 -k * n.y * n.z, 1.0 - k * n.z * n.z});
  }
  double w[3];
  Mat3<double> V;
  eigen_sym3(S, w, V);
  const double floor_value = fmax(w[2], 1e-12) * 1e-3;
  double e[3];
  for (int j = 0; j < 3; ++j) e[j] = fmax(w[j], floor_value);
  return cast_sym<float>(from_eigen(V, e));
}

// Sample covariance of k points, accumulated in double relative to the query point so that float
// coordinates tens of metres from the origin do not swamp centimetre-scale spreads.
// `neighbor(i)` returns the i-th neighbour as a Vec3f.
template <typename NeighborFn>
CANYON_HD Sym3f covariance_from_neighbors(Vec3f query, int k, NeighborFn neighbor, CovarianceRegularization mode) {
  double sx = 0, sy = 0, sz = 0;
  Sym3d sq{0, 0, 0, 0, 0, 0};
  for (int i = 0; i < k; ++i) {
    const Vec3f p = neighbor(i);
    const double dx = double(p.x) - query.x, dy = double(p.y) - query.y, dz = double(p.z) - query.z;
    sx += dx;
    sy += dy;
    sz += dz;
    sq.xx += dx * dx;
    sq.xy += dx * dy;
    sq.xz += dx * dz;
    sq.yy += dy * dy;
    sq.yz += dy * dz;
    sq.zz += dz * dz;
  }
  const double inv = 1.0 / k;
  const double mx = sx * inv, my = sy * inv, mz = sz * inv;
  const Sym3d C{sq.xx * inv - mx * mx, sq.xy * inv - mx * my, sq.xz * inv - mx * mz,
                sq.yy * inv - my * my, sq.yz * inv - my * mz, sq.zz * inv - mz * mz};
  return regularize_covariance(C, mode);
}

}  // namespace canyon
