// The CPU backend's two builds of the NDT kernel (baseline x86-64 and AVX2, cpu/isa.hpp) give the same bits:
// the same linear system at every iteration, so the same pose, error and iteration count, for ndt and
// ndt-omp, on a synthetic street and on the real HDL-32E pair. Skips where the CPU lacks x86-64-v3.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/odometry/register_scans.hpp"
#include "cpu/cpu_backend.hpp"
#include "cpu/isa.hpp"
#include "tests/support/real_pair.hpp"
#include "tests/support/synthetic_scene.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

// Puts back the automatic choice when a test ends.
struct ForcedIsa {
  ~ForcedIsa() { cpu::force_isa(cpu::supported_isa()); }
};

RegistrationResult register_with(cpu::Isa isa, const PointCloud& target, const PointCloud& source,
                                 const Eigen::Isometry3d& guess, const std::string& method) {
  EXPECT_TRUE(cpu::force_isa(isa));
  cpu::CpuBackend backend(2);
  OdometryParams params;
  params.method = method;
  return register_scans(backend, target, source, guess, params);
}

void expect_same_bits(const PointCloud& target, const PointCloud& source, const Eigen::Isometry3d& guess,
                      const std::string& what) {
  for (const std::string method : {"ndt", "ndt-omp"}) {
    const RegistrationResult a = register_with(cpu::Isa::kBaseline, target, source, guess, method);
    const RegistrationResult b = register_with(cpu::Isa::kAvx2, target, source, guess, method);
    EXPECT_EQ(std::memcmp(a.T_target_source.data(), b.T_target_source.data(), 16 * sizeof(double)), 0)
        << what << " " << method;
    EXPECT_EQ(std::memcmp(a.H.data(), b.H.data(), 36 * sizeof(double)), 0) << what << " " << method;
    EXPECT_EQ(a.error, b.error) << what << " " << method;
    EXPECT_EQ(a.iterations, b.iterations) << what << " " << method;
    EXPECT_GT(a.iterations, 1) << what << " " << method;
    std::printf("%-16s %-8s %2d iterations, baseline and avx2 poses bit-identical\n", what.c_str(), method.c_str(),
                a.iterations);
  }
}

#define CANYON_REQUIRE_AVX2()                                                                        \
  if (cpu::supported_isa() != cpu::Isa::kAvx2)                                                       \
  GTEST_SKIP() << "only the baseline build runs here (a CPU without x86-64-v3, or a build by a compiler " \
                  "other than GCC)"

TEST(CpuIsa, AutomaticChoiceFollowsTheCpu) {
  ForcedIsa restore;
  EXPECT_EQ(cpu::active_isa(), cpu::supported_isa());
  EXPECT_TRUE(cpu::force_isa(cpu::Isa::kBaseline));
  EXPECT_EQ(cpu::active_isa(), cpu::Isa::kBaseline);
  EXPECT_EQ(cpu::force_isa(cpu::Isa::kAvx2), cpu::supported_isa() == cpu::Isa::kAvx2);
  std::printf("this CPU runs the %s build\n", cpu::isa_name(cpu::supported_isa()));
}

TEST(CpuIsa, NdtBuildsAgreeBitForBitOnASyntheticStreet) {
  CANYON_REQUIRE_AVX2();
  ForcedIsa restore;
  const test::SyntheticScene scene = test::make_street_scene(7);
  Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
  T_world_target.translation() = Eigen::Vector3d(3.0, 0.2, 1.8);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = Eigen::Vector3d(1.0, 0.05, 0.01);
  motion.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const PointCloud target = test::scan_scene(scene, T_world_target);
  const PointCloud source = test::scan_scene(scene, T_world_target * motion);
  expect_same_bits(target, source, Eigen::Isometry3d::Identity(), "synthetic street");
}

TEST(CpuIsa, NdtBuildsAgreeBitForBitOnTheRealPair) {
  CANYON_REQUIRE_AVX2();
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  ForcedIsa restore;
  const test::RealPair pair = test::load_real_pair();
  expect_same_bits(pair.target, pair.source, Eigen::Isometry3d::Identity(), "real pair");
}

}  // namespace
}  // namespace canyon
