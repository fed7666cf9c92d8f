// The normal of a scatter matrix: an eigenvector of its smallest eigenvalue, the one the Jacobi
// decomposition finds, and a defined answer where the eigenvalue is double or the matrix is empty.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/covariance.hpp"
#include "core/math/sym3_eigen.hpp"

namespace canyon {
namespace {

// R diag(w) R^T for a random rotation R.
Sym3d with_eigenvalues(std::mt19937& rng, const double w[3], Mat3<double>& R) {
  std::normal_distribution<double> g;
  Vec3d a{g(rng), g(rng), g(rng)}, b{g(rng), g(rng), g(rng)};
  a = (1.0 / std::sqrt(squared_norm(a))) * a;
  b = b - dot(a, b) * a;
  b = (1.0 / std::sqrt(squared_norm(b))) * b;
  const Vec3d c = cross(a, b);
  const Vec3d cols[3] = {a, b, c};
  for (int j = 0; j < 3; ++j) R.m[j] = cols[j].x, R.m[3 + j] = cols[j].y, R.m[6 + j] = cols[j].z;
  return from_eigen(R, w);
}

double residual(const Sym3d& S, Vec3d n, double lambda) {
  const Vec3d Sn{S.xx * n.x + S.xy * n.y + S.xz * n.z, S.xy * n.x + S.yy * n.y + S.yz * n.z,
                 S.xz * n.x + S.yz * n.y + S.zz * n.z};
  return std::sqrt(squared_norm(Sn - lambda * n));
}

TEST(SmallestEigenvector, FindsTheNormalOfSurfacePatchesAtEveryScale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    // From a flat disc (1e-9) to a blob (0.5 of the middle eigenvalue), at scales from 1e-6 to 1e2.
    const double scale = std::pow(10.0, -6.0 + 8.0 * u(rng));
    const double mid = 0.05 + 0.95 * u(rng);
    const double w[3] = {scale * mid * std::pow(10.0, -9.0 + 8.7 * u(rng)), scale * mid, scale};
    Mat3<double> R;
    const Sym3d S = with_eigenvalues(rng, w, R);
    const Vec3d n = smallest_eigenvector(S);
    const Vec3d truth{R.m[0], R.m[3], R.m[6]};
    EXPECT_NEAR(squared_norm(n), 1.0, 1e-14);
    EXPECT_GT(std::fabs(dot(n, truth)), 1.0 - 1e-12) << "trial " << trial;
    EXPECT_LT(residual(S, n, w[0]), 1e-12 * scale) << "trial " << trial;
  }
}

TEST(SmallestEigenvector, TheRegularisedCovarianceIsTheJacobiOne) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double w[3] = {1e-4 * u(rng), 0.1 + 0.4 * u(rng), 0.6 + u(rng)};
    Mat3<double> R;
    const Sym3d S = with_eigenvalues(rng, w, R);
    double jw[3];
    Mat3<double> V;
    eigen_sym3(S, jw, V);
    const double e[3] = {1e-3, 1.0, 1.0};
    const Sym3f jacobi = cast_sym<float>(from_eigen(V, e));
    const Sym3f plane = regularize_covariance(S, CovarianceRegularization::kPlane);
    const float a[6] = {jacobi.xx, jacobi.xy, jacobi.xz, jacobi.yy, jacobi.yz, jacobi.zz};
    const float b[6] = {plane.xx, plane.xy, plane.xz, plane.yy, plane.yz, plane.zz};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[i], b[i], 1e-7f) << "trial " << trial << " entry " << i;
  }
}

TEST(SmallestEigenvector, ADoubleEigenvalueGivesAVectorOfItsPlane) {
  std::mt19937 rng(3);
  for (const double small : {0.0, 1e-6, 0.3}) {
    // Points on a line (small = 0), a thin rod, and a cigar: the two smallest eigenvalues equal.
    const double w[3] = {small, small, 1.0};
    Mat3<double> R;
    const Sym3d S = with_eigenvalues(rng, w, R);
    const Vec3d n = smallest_eigenvector(S);
    const Vec3d axis{R.m[2], R.m[5], R.m[8]};
    EXPECT_NEAR(squared_norm(n), 1.0, 1e-12) << small;
    EXPECT_LT(std::fabs(dot(n, axis)), 1e-6) << small;
    EXPECT_LT(residual(S, n, small), 1e-6) << small;
  }
}

TEST(SmallestEigenvector, AnEmptyMatrixGivesTheFirstAxisAndAnIsotropicOneAUnitVector) {
  const Vec3d zero = smallest_eigenvector(Sym3d{0, 0, 0, 0, 0, 0});
  EXPECT_EQ(zero.x, 1.0);
  EXPECT_EQ(zero.y, 0.0);
  EXPECT_EQ(zero.z, 0.0);
  const Vec3d ball = smallest_eigenvector(Sym3d{2, 0, 0, 2, 0, 2});
  EXPECT_NEAR(squared_norm(ball), 1.0, 1e-12);
}

TEST(SmallestEigenvector, ANonFiniteMatrixGivesANonFiniteNormal) {
  const Vec3d n = smallest_eigenvector(Sym3d{NAN, 0, 0, 1, 0, 1});
  EXPECT_FALSE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
}

}  // namespace
}  // namespace canyon
