// canyon's `ndt` against PCL 1.13's NormalDistributionsTransform itself, on the real HDL-32E pair: the same
// downsampled clouds, resolution, step size, epsilon, iteration cap and initial guess (the identity).
// Under PCL's own convergence rule canyon must give PCL's final pose within 1 mm / 0.01 deg and its score
// within 1e-4 relative; under canyon's default rule it must land on the same optimum, where PCL at its
// usual epsilon of 0.01 stops after one step (printed, not asserted: that is PCL's behaviour, not ours).
#include <gtest/gtest.h>

#include "core/odometry/frame_step.hpp"
#include "core/odometry/register_scans.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/registration/pcl_ndt_reference.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/real_pair.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

std::vector<float> xyz_of(const PointCloud& cloud) {
  std::vector<float> xyz;
  for (const Vec3f& p : cloud.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
  return xyz;
}

Eigen::Isometry3d from_row_major(const std::array<double, 16>& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = m[4 * r + c];
  return T;
}

struct Downsampled {
  PointCloud target, source;
};

// The pair as canyon's frame step downsamples it (leaf 0.25 m, range 0.5-120 m): both programs get these.
Downsampled downsampled_pair(Backend& backend) {
  const test::RealPair pair = test::load_real_pair();
  OdometryParams params;
  params.method = "ndt";
  const FrameStep step(backend, params);
  const auto I = Eigen::Isometry3d::Identity();
  return {backend.download(*step.run(pair.target, nullptr, I).cloud),
          backend.download(*step.run(pair.source, nullptr, I).cloud)};
}

TEST(NdtAgainstPcl, SamePoseAndScoreAsPclUnderItsOwnRule) {
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  cpu::CpuBackend backend(2);
  const Downsampled d = downsampled_pair(backend);
  for (const double resolution : {1.0, 3.0}) {
    test::PclNdtSettings pcl_settings;
    pcl_settings.resolution = resolution;
    pcl_settings.transformation_epsilon = 1e-6;
    const test::PclNdtResult pcl = test::pcl_ndt(xyz_of(d.target), xyz_of(d.source), pcl_settings);

    OdometryParams params;
    params.method = "ndt";
    params.downsample.leaf = 0.0f;  // the clouds are downsampled already
    params.voxel_resolution = float(resolution);
    params.ndt.solver.transformation_epsilon = 1e-6;
    params.ndt.solver.pcl_convergence = true;
    const RegistrationResult ours = register_scans(backend, d.target, d.source, Eigen::Isometry3d::Identity(), params);
    const test::PoseError e = test::pose_error(from_row_major(pcl.T_target_source), ours.T_target_source);
    const double score = -ours.error / double(d.source.size());
    std::printf("resolution %.0f m: PCL %d iterations, score %.6f; canyon %d iterations, score %.6f; %.3f mm %.5f deg\n",
                resolution, pcl.iterations, pcl.transformation_probability, ours.iterations, score,
                1e3 * e.translation, e.rotation_deg);
    EXPECT_LT(e.translation, 1e-3) << "resolution " << resolution;
    EXPECT_LT(e.rotation_deg, 0.01) << "resolution " << resolution;
    EXPECT_NEAR(score, pcl.transformation_probability, 1e-4 * std::abs(pcl.transformation_probability));

    // canyon's defaults reach the same optimum.
    params.ndt.solver = NdtSolverParams{};
    const RegistrationResult fixed = register_scans(backend, d.target, d.source, Eigen::Isometry3d::Identity(), params);
    const test::PoseError f = test::pose_error(from_row_major(pcl.T_target_source), fixed.T_target_source);
    EXPECT_TRUE(fixed.converged);
    EXPECT_LT(f.translation, 1e-3) << "resolution " << resolution;
    EXPECT_LT(f.rotation_deg, 0.05) << "resolution " << resolution;

    pcl_settings.transformation_epsilon = 0.01;
    const test::PclNdtResult usual = test::pcl_ndt(xyz_of(d.target), xyz_of(d.source), pcl_settings);
    const test::PoseError u = test::pose_error(from_row_major(pcl.T_target_source), from_row_major(usual.T_target_source));
    std::printf("  canyon defaults: %d iterations, %.3f mm %.5f deg from PCL's tight result; PCL at epsilon 0.01: "
                "%d iteration(s), %.1f cm away\n",
                fixed.iterations, 1e3 * f.translation, f.rotation_deg, usual.iterations, 100 * u.translation);
  }
}

}  // namespace
}  // namespace canyon
