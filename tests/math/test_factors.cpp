// The per-point math of core/math checked against finite differences and closed forms.
#include <gtest/gtest.h>

#include <random>

#include "core/math/covariance.hpp"
#include "core/math/gicp_factor.hpp"
#include "core/math/se3.hpp"
#include "core/math/voxel_key.hpp"

namespace canyon {
namespace {

Eigen::Vector3d ev(Vec3f v) { return {v.x, v.y, v.z}; }
Eigen::Matrix3d em(const Sym3f& s) {
  Eigen::Matrix3d m;
  m << s.xx, s.xy, s.xz, s.xy, s.yy, s.yz, s.xz, s.yz, s.zz;
  return m;
}

// 0.5 * sum of r^T Omega r at T * exp(dx) in double, Omega held at T: the quantity whose gradient is b.
double half_error(const Eigen::Isometry3d& T, const Vector6d& dx, const std::vector<Vec3f>& src,
                  const std::vector<Vec3f>& dst, const std::vector<Sym3f>& cs, const std::vector<Sym3f>& ct) {
  const Eigen::Isometry3d Td = T * se3_exp(dx);
  double e = 0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const Eigen::Matrix3d omega = (em(ct[i]) + T.linear() * em(cs[i]) * T.linear().transpose()).inverse();
    const Eigen::Vector3d r = ev(dst[i]) - Td * ev(src[i]);
    e += 0.5 * r.dot(omega * r);
  }
  return e;
}

TEST(GicpFactor, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::vector<Vec3f> src, dst;
  std::vector<Sym3f> cs, ct;
  for (int i = 0; i < 50; ++i) {
    src.push_back({10 * n(rng), 10 * n(rng), 2 * n(rng)});
    dst.push_back({src.back().x + 0.3f * n(rng), src.back().y + 0.3f * n(rng), src.back().z + 0.3f * n(rng)});
    const Sym3d raw{1.0 + n(rng) * n(rng), 0.1 * n(rng), 0.1 * n(rng), 1.0 + n(rng) * n(rng), 0.1 * n(rng), 0.2};
    cs.push_back(regularize_covariance(raw, CovarianceRegularization::kPlane));
    ct.push_back(regularize_covariance(raw, CovarianceRegularization::kMinEigenvalue));
  }
  Eigen::Isometry3d T = se3_exp((Vector6d() << 0.05, -0.02, 0.3, 1.0, -0.5, 0.2).finished());
  LinearSystem6 acc;
  clear(acc);
  for (std::size_t i = 0; i < src.size(); ++i) {
    ASSERT_TRUE(accumulate_gicp_factor(to_rigidf(T), src[i], cs[i], dst[i], ct[i], RobustKernel{}, acc));
  }
  const double h = 1e-4;
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d[k] = h;
    const double numeric = (half_error(T, d, src, dst, cs, ct) - half_error(T, -d, src, dst, cs, ct)) / (2 * h);
    EXPECT_NEAR(acc.b[k], numeric, 2e-3 * std::max(1.0, std::abs(numeric))) << "component " << k;
  }
}

}  // namespace
}  // namespace canyon
