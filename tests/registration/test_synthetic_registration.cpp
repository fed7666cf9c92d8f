// Known transforms recovered on a simulated street: the scene is swept from two poses and the source is
// registered to the target from the truth perturbed by up to 0.3 m and 3 degrees.
#include <gtest/gtest.h>

#include <random>

#include "core/odometry/register_scans.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/backends.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

struct Case {
  std::string method;
  std::string backend;
  double noise;             // range noise sigma, m
  double tol_translation;   // m
  double tol_rotation_deg;  // deg
};

// gtest prints a parameter with this instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.method << "/" << c.backend << " noise " << c.noise;
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return test::identifier(info.param.method) + "_" + info.param.backend + (info.param.noise > 0 ? "_noisy" : "_exact");
}

class SyntheticRegistration : public testing::TestWithParam<Case> {};

TEST_P(SyntheticRegistration, RecoversKnownTransform) {
  const Case c = GetParam();
  OdometryParams params;
  CANYON_TEST_BACKEND(backend, c.backend);
  const test::SyntheticScene scene = test::make_street_scene(7);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  params.method = c.method;

  for (int trial = 0; trial < 4; ++trial) {
    Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
    T_world_target.translation() = Eigen::Vector3d(-20.0 + 40.0 * u(rng), 0.5 * (u(rng) - 0.5), 1.8);
    T_world_target.linear() = Eigen::AngleAxisd(0.2 * (u(rng) - 0.5), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // A frame's worth of car motion: about a metre forward and a degree or two of yaw, with pitch and roll.
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.translation() = Eigen::Vector3d(0.8 + 0.4 * u(rng), 0.2 * (u(rng) - 0.5), 0.05 * (u(rng) - 0.5));
    motion.linear() = (Eigen::AngleAxisd(0.04 * (u(rng) - 0.5), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(0.01 * (u(rng) - 0.5), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(0.01 * (u(rng) - 0.5), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    const Eigen::Isometry3d T_world_source = T_world_target * motion;

    // An HDL-64E-like pattern (64 rings, 0.1 degree columns). With 32 rings the two sweeps sample the ground
    // so differently that the G-ICP minimum itself moves by 0.05-0.15 degrees (measured), which would hide
    // the solver's precision that this test checks.
    test::SweepParams sweep;
    sweep.rings = 64;
    sweep.min_elevation_deg = -24.8;
    sweep.max_elevation_deg = 2.0;
    sweep.columns = 3600;
    sweep.range_noise = c.noise;
    sweep.seed = 100 + trial;
    const PointCloud target = test::scan_scene(scene, T_world_target, sweep);
    sweep.seed = 200 + trial;
    const PointCloud source = test::scan_scene(scene, T_world_source, sweep);

    const Eigen::Isometry3d truth = T_world_target.inverse() * T_world_source;
    const Eigen::Isometry3d guess = truth * test::random_perturbation(rng, 0.3 * u(rng), 3.0 * u(rng));
    const RegistrationResult r = register_scans(*backend, target, source, guess, params);
    const test::PoseError e = test::pose_error(truth, r.T_target_source);
    EXPECT_TRUE(r.converged) << "trial " << trial;
    EXPECT_LT(e.translation, c.tol_translation) << "trial " << trial << " iterations " << r.iterations;
    EXPECT_LT(e.rotation_deg, c.tol_rotation_deg) << "trial " << trial << " iterations " << r.iterations;
    std::printf("[%s/%s noise %.2f] trial %d: %.2f mm %.4f deg, %d iterations\n", c.method.c_str(),
                c.backend.c_str(), c.noise, trial, e.translation * 1e3, e.rotation_deg, r.iterations);
  }
}

// Tolerances (m, deg) without and with 2 cm range noise. G-ICP, VGICP and NDT reach their solvers'
// precision (NDT measured within 1.4 mm / 0.008 deg here). Point-to-point ICP pairs
// two different samplings of the same surfaces and converges 1-9 cm off along the street (measured), the
// weakness the paper's ICP row shows. A new kind of method gets 2 cm / 0.2 deg until it has its own.
struct Tolerance {
  double exact_m, exact_deg, noisy_m, noisy_deg;
};

Tolerance tolerance(const Method& m) {
  if (m.factor == FactorKind::kGicp && m.target == TargetKind::kKdTree) return {0.002, 0.02, 0.02, 0.1};
  if (m.factor == FactorKind::kGicp) return {0.005, 0.05, 0.02, 0.1};
  if (m.factor == FactorKind::kPointToPoint) return {0.1, 0.5, 0.1, 0.5};
  if (m.factor == FactorKind::kNdt) return {0.005, 0.03, 0.005, 0.03};
  return {0.02, 0.2, 0.03, 0.3};
}

// NDT voxels need ndt.min_points_per_voxel points: with 5 cm voxels over a 25 cm leaf none qualifies, and the
// registration must stop unconverged at the guess, saying why, never with a NaN pose.
TEST(NdtBadInput, NoUsableVoxelLeavesTheGuessWithAReason) {
  const test::SyntheticScene scene = test::make_street_scene(7);
  const PointCloud target = test::scan_scene(scene, Eigen::Isometry3d::Identity(), test::SweepParams{});
  cpu::CpuBackend backend(2);
  for (const std::string method : {"ndt", "ndt-omp"}) {
    OdometryParams params;
    params.method = method;
    params.voxel_resolution = 0.05f;
    Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
    guess.translation() = Eigen::Vector3d(0.3, 0.1, 0.0);
    const RegistrationResult r = register_scans(backend, target, target, guess, params);
    EXPECT_FALSE(r.converged) << method;
    EXPECT_EQ(r.stop, "no target voxel scores the scan") << method;
    EXPECT_EQ(r.inliers, 0u) << method;
    EXPECT_TRUE(r.T_target_source.matrix().allFinite()) << method;
    EXPECT_LT((r.T_target_source.translation() - guess.translation()).norm(), 1e-9) << method;
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m)) continue;  // pair registration of whole scans: the feature-wise methods need rings
    const Tolerance t = tolerance(m);
    for (const std::string& b : test::test_backends()) {
      if (!runs_on(m, b)) continue;
      out.push_back({m.name, b, 0.0, t.exact_m, t.exact_deg});
      out.push_back({m.name, b, 0.02, t.noisy_m, t.noisy_deg});
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(MethodsByBackend, SyntheticRegistration, testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace canyon
