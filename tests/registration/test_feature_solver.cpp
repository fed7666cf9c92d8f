// The feature Gauss-Newton loop (core/registration/feature_solver.hpp) on constructed factors: LeGO-LOAM's
// two steps each recover exactly the directions they solve for, and leave the others at the guess.
#include <gtest/gtest.h>

#include <random>

#include "core/math/se3.hpp"
#include "core/registration/feature_solver.hpp"
#include "cpu/cpu_backend.hpp"

namespace canyon {
namespace {

// Fixed correspondences: feature i pairs with factors_[i] whatever the pose.
class FixedMatcher final : public FeatureMatcher {
 public:
  explicit FixedMatcher(std::vector<FeatureFactor> factors) : factors_(std::move(factors)) {}
  std::size_t size() const override { return factors_.size(); }
  FeatureFactor match(std::size_t i, const SweepPose&) const override { return factors_[i]; }

 private:
  std::vector<FeatureFactor> factors_;
};

Vec3f to_vec(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }

// Ground points (z = -1.8) seen from the sensor moved by T: planes fix roll, pitch and z only.
FixedMatcher ground(const Eigen::Isometry3d& T, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<FeatureFactor> f;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d world(u(rng), u(rng), -1.8);
    f.push_back({to_vec(T.inverse() * world), 1.0f, FeatureFactorKind::kPlane, {0, 0, 1}, {1.8f, 0, 0}});
  }
  return FixedMatcher(f);
}

// Points on vertical poles: lines fix yaw, x and y only.
FixedMatcher poles(const Eigen::Isometry3d& T, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-20.0, 20.0), h(-1.5, 3.0);
  std::vector<FeatureFactor> f;
  for (int pole = 0; pole < 12; ++pole) {
    const double x = u(rng), y = u(rng);
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d world(x, y, h(rng));
      f.push_back({to_vec(T.inverse() * world), 1.0f, FeatureFactorKind::kLine, to_vec({x, y, 0.0}),
                   to_vec({x, y, 1.0})});
    }
  }
  return FixedMatcher(f);
}

Vector6d error_of(const Eigen::Isometry3d& truth, const Eigen::Isometry3d& estimate) {
  return se3_log(truth.inverse() * estimate);
}

FeatureSolverParams steps(std::array<bool, 6> free) {
  FeatureSolverParams p;
  p.max_iterations = 20;
  p.reassociate_every = 20;
  p.rotation_epsilon_deg = 1e-4;  // float residuals: steps this small are rounding
  p.translation_epsilon = 1e-5;
  p.free = free;
  return p;
}

constexpr std::array<bool, 6> kGroundStep = {true, true, false, false, false, true};
constexpr std::array<bool, 6> kEdgeStep = {false, false, true, true, true, false};

TEST(FeatureSolver, GroundStepAloneRecoversRollPitchAndZ) {
  std::mt19937 rng(1);
  const Eigen::Isometry3d truth = se3_exp((Vector6d() << 0.02, -0.03, 0.0, 0.0, 0.0, 0.12).finished());
  cpu::CpuBackend backend(2);
  const FixedMatcher planes = ground(truth, rng);
  const RegistrationResult r = align_features(backend, {&planes}, Eigen::Isometry3d::Identity(), steps(kGroundStep));
  EXPECT_TRUE(r.converged) << r.stop;
  EXPECT_LT(error_of(truth, r.T_target_source).norm(), 1e-4);
}

TEST(FeatureSolver, EdgeStepAloneRecoversYawXAndY) {
  std::mt19937 rng(2);
  const Eigen::Isometry3d truth = se3_exp((Vector6d() << 0.0, 0.0, 0.05, 0.6, -0.25, 0.0).finished());
  cpu::CpuBackend backend(2);
  const FixedMatcher lines = poles(truth, rng);
  const RegistrationResult r = align_features(backend, {&lines}, Eigen::Isometry3d::Identity(), steps(kEdgeStep));
  EXPECT_TRUE(r.converged) << r.stop;
  EXPECT_LT(error_of(truth, r.T_target_source).norm(), 1e-4);
}

TEST(FeatureSolver, AStepLeavesTheDirectionsItDoesNotSolveAtTheGuess) {
  std::mt19937 rng(3);
  const Eigen::Isometry3d truth = se3_exp((Vector6d() << 0.02, -0.03, 0.05, 0.6, -0.25, 0.12).finished());
  cpu::CpuBackend backend(2);
  const FixedMatcher planes = ground(truth, rng), lines = poles(truth, rng);
  const RegistrationResult both =
      align_features(backend, {&planes, &lines}, Eigen::Isometry3d::Identity(), steps({true, true, true, true, true, true}));
  EXPECT_LT(error_of(truth, both.T_target_source).norm(), 1e-4);
  const RegistrationResult ground_only =
      align_features(backend, {&planes, &lines}, Eigen::Isometry3d::Identity(), steps(kGroundStep));
  // Yaw, x and y were not solved for: they stay at the guess, up to the second-order coupling of composed
  // roll and pitch steps (the truth has 0.05 rad, 0.6 m and 0.25 m there).
  const Vector6d xi = se3_log(ground_only.T_target_source);
  EXPECT_LT(std::abs(xi(2)), 1e-3);
  EXPECT_LT(std::abs(xi(3)), 1e-3);
  EXPECT_LT(std::abs(xi(4)), 1e-3);
}

}  // namespace
}  // namespace canyon
