// The feature-wise methods on the real HDL-32E pair (../shared/data/fast_gicp_pair, no ring or time
// fields: rings from each variant's formula, times from the azimuth): the pair registers within 10 cm and
// 1 degree of both references, forward and inverse, and in both the faithful and the fixed modes.
#include <gtest/gtest.h>

#include "core/odometry/register_scans.hpp"
#include "core/registration/methods.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/real_pair.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

constexpr double kTolTranslation = 0.10;
constexpr double kTolRotationDeg = 1.0;

TEST(FeatureRealPair, RegistersWithinTenCentimetresAndOneDegreeOfBothReferences) {
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  const test::RealPair pair = test::load_real_pair();
  cpu::CpuBackend backend(2);
  for (const Method& m : registered_methods()) {
    if (is_point_wise(m)) continue;
    for (bool fixed : {false, true}) {
      OdometryParams params;
      params.method = m.name;
      params.loam.fixed = fixed;
      const RegistrationResult forward =
          register_scans(backend, pair.target, pair.source, Eigen::Isometry3d::Identity(), params);
      const RegistrationResult inverse =
          register_scans(backend, pair.source, pair.target, Eigen::Isometry3d::Identity(), params);
      for (const auto& [direction, T] :
           {std::pair{"forward", forward.T_target_source}, std::pair{"inverse", inverse.T_target_source.inverse()}}) {
        for (const auto& [name, ref] : {std::pair{"relative.txt", pair.fast_gicp_reference},
                                        std::pair{"T_target_source.txt", pair.small_gicp_reference}}) {
          const test::PoseError e = test::pose_error(ref, T);
          std::printf("%-5s %-8s %-7s vs %-19s %6.2f cm %6.3f deg (%s)\n", m.name.c_str(), fixed ? "fixed" : "faithful",
                      direction, name, e.translation * 100, e.rotation_deg, forward.stop.c_str());
          EXPECT_LT(e.translation, kTolTranslation) << m.name << (fixed ? " fixed " : " ") << direction << " vs " << name;
          EXPECT_LT(e.rotation_deg, kTolRotationDeg) << m.name << (fixed ? " fixed " : " ") << direction << " vs " << name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace canyon
