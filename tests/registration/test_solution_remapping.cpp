// Solution remapping (SolverParams::degeneracy_ratio): in a direction the scene does not constrain, the
// Gauss-Newton update is left out and the guess holds; the constrained directions are still solved.
#include <gtest/gtest.h>

#include <cmath>

#include "core/odometry/register_scans.hpp"
#include "core/registration/solver.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon {
namespace {

// H with x translation 1e-9 of the rest: the step leaves x alone and solves the other five exactly.
TEST(RemappedStep, DropsOnlyTheWeakDirection) {
  Matrix6d H = Matrix6d::Zero();
  H.diagonal() << 400.0, 300.0, 500.0, 1e-6, 20.0, 30.0;
  H(0, 4) = H(4, 0) = 5.0;  // rotation and translation coupled, as a real scan's are
  H(1, 5) = H(5, 1) = -3.0;
  Vector6d b;
  b << 1.0, -2.0, 0.5, 0.3, -0.4, 0.2;
  int weak = -1;
  const Vector6d dx = remapped_step(H, b, 1e-4, weak);
  EXPECT_EQ(weak, 1);
  EXPECT_NEAR(dx(3), 0.0, 1e-15);
  // The other five: the reduced system's own solution.
  const int keep[5] = {0, 1, 2, 4, 5};
  Eigen::Matrix<double, 5, 5> Hr;
  Eigen::Matrix<double, 5, 1> br;
  for (int i = 0; i < 5; ++i) {
    br(i) = b(keep[i]);
    for (int j = 0; j < 5; ++j) Hr(i, j) = H(keep[i], keep[j]);
  }
  const Eigen::Matrix<double, 5, 1> expected = Hr.ldlt().solve(-br);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(dx(keep[i]), expected(i), 1e-12) << "tangent " << keep[i];
}

// A well-conditioned H gets plain Gauss-Newton, bit for bit, with remapping on or off.
TEST(RemappedStep, AWellConditionedSystemIsSolvedAsBefore) {
  Matrix6d A = Matrix6d::Random();
  const Matrix6d H = A * A.transpose() + 10.0 * Matrix6d::Identity();
  const Vector6d b = Vector6d::Random();
  int weak = -1;
  const Vector6d on = remapped_step(H, b, 1e-3, weak);
  EXPECT_EQ(weak, 0);
  const Vector6d plain = H.ldlt().solve(-b);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(on(k), plain(k));
}

// The ratio is free of units: the same scene in millimetres (translation block scaled by 1e6 against rotation)
// finds the same weak direction.
TEST(RemappedStep, TheThresholdDoesNotDependOnUnits) {
  Matrix6d H = Matrix6d::Zero();
  H.diagonal() << 400.0, 300.0, 500.0, 1e-6, 20.0, 30.0;
  Vector6d b = Vector6d::Constant(0.1);
  int weak_m = 0, weak_mm = 0;
  remapped_step(H, b, 1e-4, weak_m);
  Matrix6d H_mm = H;
  H_mm.bottomRightCorner<3, 3>() *= 1e-6;  // a translation step in mm moves residuals in mm
  remapped_step(H_mm, b, 1e-4, weak_mm);
  EXPECT_EQ(weak_m, 1);
  EXPECT_EQ(weak_mm, 1);
}

struct CorridorRun {
  test::PoseError error;
  double along_from_guess;  // how far the result moved along the corridor from the guess, m
  RegistrationResult result;
};

// Two sweeps of a corridor along x (flat walls and ground: x is unconstrained) 1.2 m apart with a 1.5 degree
// turn, from a guess that has the travel 0.3 m short, is 0.25 m off sideways and 1 degree off in yaw.
CorridorRun register_in_corridor(const std::string& method, double degeneracy_ratio) {
  const test::SyntheticScene corridor = test::make_corridor_scene();
  test::SweepParams sweep;
  sweep.range_noise = 0.01;
  Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
  T_world_target.translation() = Eigen::Vector3d(0.0, 0.3, 1.8);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = Eigen::Vector3d(1.2, 0.05, 0.0);
  motion.linear() = Eigen::AngleAxisd(1.5 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sweep.seed = 1;
  const PointCloud target = test::scan_scene(corridor, T_world_target, sweep);
  sweep.seed = 2;
  const PointCloud source = test::scan_scene(corridor, T_world_target * motion, sweep);

  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  guess.translation() = Eigen::Vector3d(0.9, 0.3, 0.0);
  guess.linear() = Eigen::AngleAxisd(0.5 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  OdometryParams params;
  params.method = method;
  params.solver.degeneracy_ratio = degeneracy_ratio;
  cpu::CpuBackend backend(2);
  CorridorRun run;
  run.result = register_scans(backend, target, source, guess, params);
  run.error = test::pose_error(motion, run.result.T_target_source);
  run.along_from_guess = run.result.T_target_source.translation().x() - guess.translation().x();
  return run;
}

TEST(SolutionRemapping, TheGuessHoldsAlongACorridorAndTheRestIsSolved) {
  for (const std::string method : {"gicp", "vgicp"}) {
    const CorridorRun off = register_in_corridor(method, 0.0);
    const CorridorRun on = register_in_corridor(method, SolverParams{}.degeneracy_ratio);
    std::printf("[%s] remapping off: moved %.3f m along the corridor from the guess, %d weak; on: %.4f m, %d weak; "
                "sideways %.4f m, yaw error %.4f deg\n",
                method.c_str(), off.along_from_guess, off.result.remapped_directions, on.along_from_guess,
                on.result.remapped_directions, on.result.T_target_source.translation().y() - 0.05, on.error.rotation_deg);
    EXPECT_EQ(off.result.remapped_directions, 0) << method;
    EXPECT_GE(on.result.remapped_directions, 1) << method;
    EXPECT_TRUE(on.result.converged) << method;
    EXPECT_LT(std::abs(on.along_from_guess), 0.01) << method;
    // Sideways, height and the turn come out as with a constrained scene.
    EXPECT_LT(std::abs(on.result.T_target_source.translation().y() - 0.05), 0.02) << method;
    EXPECT_LT(std::abs(on.result.T_target_source.translation().z()), 0.02) << method;
    EXPECT_LT(on.error.rotation_deg, 0.1) << method;
  }
}

}  // namespace
}  // namespace canyon
