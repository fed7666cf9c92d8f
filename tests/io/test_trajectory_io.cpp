// KITTI and TUM trajectories and KITTI calibrations: exact round trips, normalised quaternions, line-numbered errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

Trajectory random_trajectory(std::size_t n) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Trajectory t;
  double stamp = 1305031102.175304;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(100 * g(rng), 100 * g(rng), g(rng) / 3.0);
    stamp += 0.1 + 1e-3 * g(rng);
    t.push_back(stamp, pose);
  }
  return t;
}

TEST(TrajectoryIo, KittiRoundTripIsExact) {
  const auto dir = test::temp_dir("io_traj_kitti");
  const Trajectory t = random_trajectory(50);
  write_trajectory(dir / "a.txt", t, TrajectoryFormat::kKitti);
  const Trajectory back = read_trajectory(dir / "a.txt", TrajectoryFormat::kKitti);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(back.stamps[i], double(i));  // KITTI has no stamps: frame indices
    EXPECT_TRUE(back.poses[i].matrix() == t.poses[i].matrix()) << "pose " << i;
  }
}

TEST(TrajectoryIo, TumRoundTripKeepsStampsExactly) {
  const auto dir = test::temp_dir("io_traj_tum");
  const Trajectory t = random_trajectory(50);
  write_trajectory(dir / "a.txt", t, TrajectoryFormat::kTum);
  const Trajectory back = read_trajectory(dir / "a.txt", TrajectoryFormat::kTum);
  ASSERT_EQ(back.size(), t.size());
  EXPECT_EQ(back.stamps, t.stamps);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_TRUE(back.poses[i].translation() == t.poses[i].translation());
    EXPECT_LT((back.poses[i].linear() - t.poses[i].linear()).norm(), 1e-14);
  }
  const std::string text = test::read_file(dir / "a.txt");
  EXPECT_EQ(text.find('e'), std::string::npos) << "stamps and values in plain notation expected:\n"
                                               << text.substr(0, 200);
}

TEST(TrajectoryIo, WritersAreDeterministic) {
  const auto dir = test::temp_dir("io_traj_det");
  const Trajectory t = random_trajectory(20);
  for (auto format : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum}) {
    write_trajectory(dir / "a.txt", t, format);
    write_trajectory(dir / "b.txt", t, format);
    EXPECT_EQ(test::read_file(dir / "a.txt"), test::read_file(dir / "b.txt"));
  }
}

TEST(TrajectoryIo, TumQuaternionsAreNormalisedAndCommentsSkipped) {
  const auto dir = test::temp_dir("io_traj_norm");
  test::write_file(dir / "a.txt", "# timestamp tx ty tz qx qy qz qw\n\n1.5 1 2 3 0 0 2 2\n");
  const Trajectory t = read_trajectory(dir / "a.txt", TrajectoryFormat::kTum);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.stamps[0], 1.5);
  const Eigen::Matrix3d R = t.poses[0].linear();
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R(0, 1), -1.0, 1e-15);  // 90 degrees about z
  EXPECT_EQ(t.poses[0].translation(), Eigen::Vector3d(1, 2, 3));
}

TEST(TrajectoryIo, MalformedLinesNameTheLine) {
  const auto dir = test::temp_dir("io_traj_bad");
  test::write_file(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "k.txt", TrajectoryFormat::kKitti); }, "k.txt",
                     "line 2: expected 12 numbers", "found 11");
  test::write_file(dir / "t.txt", "# header\n1.0 0 0 0 0 0 0 1\n2.0 0 x 0 0 0 0 1\n");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "t.txt", TrajectoryFormat::kTum); }, "t.txt",
                     "line 3: 'x' is not a number");
  test::write_file(dir / "q.txt", "1.0 0 0 0 0 0 0 0\n");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "q.txt", TrajectoryFormat::kTum); }, "q.txt",
                     "line 1: the quaternion has zero length");
  test::write_file(dir / "n.txt", "1.0 nan 0 0 0 0 0 1\n");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "n.txt", TrajectoryFormat::kTum); }, "n.txt", "line 1: non-finite");
  test::write_file(dir / "m.txt", "0.0 0 0 0 0 0 0 1\n0.2 1 0 0 0 0 0 1\n0.1 2 0 0 0 0 0 1\n");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "m.txt", TrajectoryFormat::kTum); }, "m.txt",
                     "line 3: stamp 0.100000000 is before the previous pose's 0.200000000");
  // Equal stamps are kept, as evo keeps them (the TUM ground truth fr2_desk repeats some).
  test::write_file(dir / "d.txt", "0.0 0 0 0 0 0 0 1\n0.1 1 0 0 0 0 0 1\n0.1 2 0 0 0 0 0 1\n");
  EXPECT_EQ(read_trajectory(dir / "d.txt", TrajectoryFormat::kTum).size(), 3u);
  test::write_file(dir / "e.txt", "# nothing\n");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "e.txt", TrajectoryFormat::kTum); }, "e.txt", "no poses");
  EXPECT_INPUT_ERROR([&] { read_trajectory(dir / "absent.txt", TrajectoryFormat::kKitti); }, "absent.txt",
                     "no such file");
  Trajectory broken = random_trajectory(3);
  broken.stamps.pop_back();
  EXPECT_INPUT_ERROR([&] { write_trajectory(dir / "w.txt", broken, TrajectoryFormat::kTum); }, "w.txt",
                     "2 stamps for 3 poses");
}

// Rotations printed with 4 decimals are orthonormal to ~1e-4 only: read as the nearest rotation (with a
// warning); a matrix that is no rotation (all zero, a reflection) is an error naming the file and line.
TEST(TrajectoryIo, KittiRotationsAreOrthonormalOrRefused) {
  const auto dir = test::temp_dir("io_traj_rotations");
  {
    std::ofstream f(dir / "four_decimals.txt");
    f << "0.8660 -0.5000 0.0000 1.0 0.5000 0.8660 0.0000 2.0 0.0000 0.0000 1.0000 3.0\n";
    f << "1 0 0 0 0 1 0 0 0 0 1 0\n";
  }
  const Trajectory t = read_trajectory(dir / "four_decimals.txt", TrajectoryFormat::kKitti);
  ASSERT_EQ(t.size(), 2u);
  const Eigen::Matrix3d R = t.poses[0].linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(R(0, 0), std::cos(M_PI / 6), 1e-4);
  EXPECT_EQ(t.poses[0].translation(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_TRUE(t.poses[1].matrix() == Eigen::Matrix4d::Identity());

  for (const char* bad : {"0 0 0 1 0 0 0 2 0 0 0 3", "-1 0 0 0 0 1 0 0 0 0 1 0", "1 0 0 0 0 1 0.1 0 0 0 1 0"}) {
    std::ofstream(dir / "bad.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n" << bad << "\n";
    try {
      read_trajectory(dir / "bad.txt", TrajectoryFormat::kKitti);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.txt"), std::string::npos) << what;
      EXPECT_NE(what.find("line 2"), std::string::npos) << what;
      EXPECT_NE(what.find("not a rotation"), std::string::npos) << what;
    }
  }
}

TEST(TrajectoryIo, KittiCalibrationWithOrWithoutLabels) {
  const auto dir = test::temp_dir("io_calib");
  const std::string tr = "0 -1 0 0.1 0 0 -1 0.2 1 0 0 0.3";
  test::write_file(dir / "calib.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nP1: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: " + tr + "\n");
  test::write_file(dir / "bare.txt", tr + "\n");
  for (const char* name : {"calib.txt", "bare.txt"}) {
    const Eigen::Isometry3d T = read_kitti_calibration(dir / name);
    EXPECT_EQ(T(0, 1), -1.0) << name;
    EXPECT_EQ(T(2, 0), 1.0) << name;
    EXPECT_EQ(T.translation(), Eigen::Vector3d(0.1, 0.2, 0.3)) << name;
    EXPECT_EQ(T.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1)) << name;
  }
  test::write_file(dir / "short.txt", "Tr: 1 2 3\n");
  EXPECT_INPUT_ERROR([&] { read_kitti_calibration(dir / "short.txt"); }, "short.txt", "line 1: Tr: takes 12 numbers");
  test::write_file(dir / "none.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_INPUT_ERROR([&] { read_kitti_calibration(dir / "none.txt"); }, "none.txt", "no 'Tr:' line");
}

TEST(TrajectoryIo, RealEvoFiles) {
  CANYON_REQUIRE_DATA("evo_trajectories");
  const auto dir = test::data_dir() / "evo_trajectories";
  const Trajectory kitti = read_trajectory(dir / "KITTI_00_gt.txt", TrajectoryFormat::kKitti);
  EXPECT_EQ(kitti.size(), 4541u);
  const Trajectory tum = read_trajectory(dir / "fr2_desk_groundtruth.txt", TrajectoryFormat::kTum);
  EXPECT_GT(tum.size(), 1000u);
  const Eigen::Isometry3d Tr = read_kitti_calibration(dir / "KITTI_00_calib_Tr.txt");
  EXPECT_NEAR(Tr(0, 1), -9.999672484946e-01, 1e-15);
  EXPECT_NEAR(Tr.translation().z(), -2.921968648686e-01, 1e-15);

  // The KITTI file survives canyon's writer bit for bit.
  const auto out = test::temp_dir("io_evo") / "gt.txt";
  write_trajectory(out, kitti, TrajectoryFormat::kKitti);
  const Trajectory back = read_trajectory(out, TrajectoryFormat::kKitti);
  for (std::size_t i = 0; i < kitti.size(); ++i) ASSERT_TRUE(back.poses[i].matrix() == kitti.poses[i].matrix());
}

}  // namespace
}  // namespace canyon
