// The real HDL-32E pair: every method lands within 4 cm and 0.45 degrees of BOTH references (which differ
// from each other by 1.9 cm and 0.22 degrees), from the identity and from each reference composed with
// perturbations of 0.5 m and 10 degrees about random axes, forward and inverse.
#include <gtest/gtest.h>

#include <random>

#include "core/odometry/register_scans.hpp"
#include "core/registration/methods.hpp"
#include "tests/support/backends.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/real_pair.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

constexpr double kTolTranslation = 0.04;
constexpr double kTolRotationDeg = 0.45;

struct Case {
  std::string method, backend;
};

// gtest prints a parameter with this instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.method << "/" << c.backend;
}

class RealPairRegistration : public testing::TestWithParam<Case> {};

void expect_near_both(const test::RealPair& pair, const Eigen::Isometry3d& T, const std::string& what) {
  for (const auto& [name, ref] : {std::pair{"relative.txt", pair.fast_gicp_reference},
                                  std::pair{"T_target_source.txt", pair.small_gicp_reference}}) {
    const test::PoseError e = test::pose_error(ref, T);
    EXPECT_LT(e.translation, kTolTranslation) << what << " vs " << name;
    EXPECT_LT(e.rotation_deg, kTolRotationDeg) << what << " vs " << name;
    std::printf("  %-32s vs %-20s %6.2f cm %6.3f deg\n", what.c_str(), name, e.translation * 100, e.rotation_deg);
  }
}

TEST_P(RealPairRegistration, FromIdentityAndPerturbedReferences) {
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  const Case c = GetParam();
  CANYON_TEST_BACKEND(backend, c.backend);
  const test::RealPair pair = test::load_real_pair();
  OdometryParams params;
  params.method = c.method;

  expect_near_both(pair, register_scans(*backend, pair.target, pair.source, Eigen::Isometry3d::Identity(), params)
                             .T_target_source,
                   "forward from identity");
  const Eigen::Isometry3d inverse =
      register_scans(*backend, pair.source, pair.target, Eigen::Isometry3d::Identity(), params).T_target_source;
  expect_near_both(pair, inverse.inverse(), "inverse from identity");

  std::mt19937 rng(11);
  for (const auto& ref : {pair.fast_gicp_reference, pair.small_gicp_reference}) {
    for (int trial = 0; trial < 2; ++trial) {
      const Eigen::Isometry3d guess = ref * test::random_perturbation(rng, 0.5, 10.0);
      expect_near_both(pair, register_scans(*backend, pair.target, pair.source, guess, params).T_target_source,
                       "forward from perturbed reference");
      const Eigen::Isometry3d back =
          register_scans(*backend, pair.source, pair.target, guess.inverse(), params).T_target_source;
      expect_near_both(pair, back.inverse(), "inverse from perturbed reference");
    }
  }
}

TEST_P(RealPairRegistration, PlyCopyAlignsTheSame) {
  CANYON_REQUIRE_DATA("small_gicp_pair");
  const Case c = GetParam();
  CANYON_TEST_BACKEND(backend, c.backend);
  OdometryParams params;
  params.method = c.method;
  const test::RealPair pcd = test::load_real_pair(false);
  const test::RealPair ply = test::load_real_pair(true);
  const auto a = register_scans(*backend, pcd.target, pcd.source, Eigen::Isometry3d::Identity(), params);
  const auto b = register_scans(*backend, ply.target, ply.source, Eigen::Isometry3d::Identity(), params);
  const test::PoseError e = test::pose_error(a.T_target_source, b.T_target_source);
  EXPECT_LT(e.translation, 1e-6);
  EXPECT_LT(e.rotation_deg, 1e-5);
}

// Every registered method but point-to-point ICP, which is not meant to converge from 10 degrees off.
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m) || m.factor == FactorKind::kPointToPoint) continue;
    for (const std::string& b : test::test_backends()) {
      if (runs_on(m, b)) out.push_back({m.name, b});
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(MethodsByBackend, RealPairRegistration, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& i) {
                           return test::identifier(i.param.method + "_" + i.param.backend);
                         });

}  // namespace
}  // namespace canyon
