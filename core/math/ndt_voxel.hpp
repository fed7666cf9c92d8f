#pragma once
// One NDT voxel's normal distribution from its points, as PCL 1.13's VoxelGridCovariance computes it: the
// sample covariance (divided by n - 1), eigenvalues below a fraction of the largest raised to it (Magnusson
// 2009, Eq. 6.11), and the inverse the score evaluates. Both backends accumulate the sums in double in point
// order and call this, so their voxel maps agree bit for bit.
#include <stdint.h>

#include "core/math/sym3_eigen.hpp"

namespace canyon {

struct NdtVoxelParams {
  int min_points = 6;               // PCL's minimum points per voxel
  double eigenvalue_ratio = 0.01;   // PCL's min_covar_eigvalue_mult
};

// sum = sum of p, scatter = sum of p p^T over the voxel's n points. Returns false for a voxel the score must
// skip (too few points, or a covariance without a positive largest eigenvalue); mean is written either way.
CANYON_HD bool ndt_voxel_distribution(Vec3d sum, const Sym3d& scatter, uint32_t n, const NdtVoxelParams& params,
                                      Vec3f& mean, Sym3f& inverse_covariance) {
  const double inv_n = 1.0 / double(n);
  const Vec3d m = inv_n * sum;
  mean = cast_v3<float>(m);
  inverse_covariance = Sym3f{0, 0, 0, 0, 0, 0};
  if (n < uint32_t(params.min_points) || n < 2) return false;
  const double s = 1.0 / (double(n) - 1.0);
  Sym3d C{(scatter.xx - sum.x * m.x) * s, (scatter.xy - sum.x * m.y) * s, (scatter.xz - sum.x * m.z) * s,
          (scatter.yy - sum.y * m.y) * s, (scatter.yz - sum.y * m.z) * s, (scatter.zz - sum.z * m.z) * s};
  double w[3];
  Mat3<double> V;
  eigen_sym3(C, w, V);
  if (w[0] < -1e-12 || w[1] < -1e-12 || !(w[2] > 0.0)) return false;
  const double floor_value = params.eigenvalue_ratio * w[2];
  if (w[0] < floor_value) {
    w[0] = floor_value;
    if (w[1] < floor_value) w[1] = floor_value;
    C = from_eigen(V, w);
  }
  Sym3d inv;
  if (!inverse(C, inv)) return false;
  inverse_covariance = cast_sym<float>(inv);
  return true;
}

// The scatter sum accumulates p p^T of float points in double.
CANYON_HD void add_outer_product(Sym3d& s, Vec3f p) {
  const double x = p.x, y = p.y, z = p.z;
  s.xx += x * x;
  s.xy += x * y;
  s.xz += x * z;
  s.yy += y * y;
  s.yz += y * z;
  s.zz += z * z;
}

}  // namespace canyon
