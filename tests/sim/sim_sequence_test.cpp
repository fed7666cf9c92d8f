// `canyon simulate` output is a sequence the spine reads back: scans with every field, stamps from
// times.txt, ground truth in both formats, factors.csv consistent with the scans and the ground truth.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/io/trajectory_io.hpp"
#include "tests/support/test_data.hpp"
#include "tools/sim/factors.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(Sequence, SimulatedDriveReadsBackAsASequence) {
  const auto root = canyon::test::temp_dir("sim_sequence");
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = 3;
  options.output = root;
  std::size_t reported = 0;
  run_simulation(options, [&](const SimulationProgress& p) { reported = p.frames_done; });
  EXPECT_EQ(reported, 3u);

  const Sequence seq = open_sequence(root);
  ASSERT_EQ(seq.scans.size(), 3u);
  EXPECT_EQ(seq.stamp_source, "times.txt");
  ASSERT_TRUE(seq.ground_truth.has_value());
  ASSERT_EQ(seq.ground_truth->size(), 3u);
  ASSERT_TRUE(seq.factors_csv.has_value());
  const Trajectory tum = read_trajectory(root / "groundtruth_tum.txt", TrajectoryFormat::kTum);
  ASSERT_EQ(tum.size(), 3u);

  const auto rows = read_csv(root / "factors.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"frame", "stamp", "motion_difference", "moving_share", "mask_elevation_deg"}));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(seq.stamps[k], 0.1 * double(k), 1e-9);
    EXPECT_NEAR(tum.stamps[k], seq.stamps[k], 1e-6);
    EXPECT_TRUE(tum.poses[k].isApprox(seq.ground_truth->poses[k], 1e-6));
    const PointCloud scan = read_scan(seq.scans[k]);
    ASSERT_TRUE(scan.has_intensity() && scan.has_ring() && scan.has_time() && scan.has_label() && scan.has_moving());
    EXPECT_GT(scan.size(), 40000u);
    EXPECT_GE(*std::min_element(scan.time.begin(), scan.time.end()), 0.0f);
    EXPECT_LT(*std::max_element(scan.time.begin(), scan.time.end()), 0.1f);
    EXPECT_EQ(std::stoul(rows[k + 1][0]), k);
    EXPECT_NEAR(std::stod(rows[k + 1][3]), moving_share(scan), 1e-8) << "moving share of the written scan";
    if (k + 1 < 3) {
      const double from_truth = motion_difference(seq.ground_truth->poses[k], seq.ground_truth->poses[k + 1]);
      EXPECT_NEAR(std::stod(rows[k + 1][2]), from_truth, 1e-5) << "motion difference from the written ground truth";
    }
  }
  std::filesystem::remove_all(root);
}

TEST(Sequence, DrivesAlongAGivenKittiTrajectoryInTheLidarFrame) {
  const auto root = canyon::test::temp_dir("sim_given");
  // A camera-frame KITTI trajectory (z forward, x right, y down) turning gently, and a calib whose Tr is
  // KITTI's axis swap, so that in the LiDAR frame the drive runs along x.
  std::ofstream poses(root / "poses.txt");
  for (int i = 0; i < 12; ++i) {
    const double yaw = 0.01 * i, forward = 1.0 * i;
    const double c = std::cos(yaw), s = std::sin(yaw);
    poses << c << " 0 " << s << " " << forward * s << " 0 1 0 0 " << -s << " 0 " << c << " " << forward * c << "\n";
  }
  poses.close();
  std::ofstream calib(root / "calib.txt");
  calib << "Tr: 0 -1 0 0 0 0 -1 0 1 0 0 0\n";
  calib.close();
  SimulationOptions options;
  options.preset = Preset::kOpen;
  options.frames = 50;  // more than the trajectory holds: clipped to whole sweeps
  options.trajectory = root / "poses.txt";
  options.calibration = root / "calib.txt";
  options.output = root / "seq";
  run_simulation(options);
  const Sequence seq = open_sequence(root / "seq");
  ASSERT_EQ(seq.scans.size(), 11u);
  ASSERT_TRUE(seq.ground_truth.has_value());
  const Eigen::Isometry3d last = seq.ground_truth->poses.back();
  EXPECT_NEAR(last.translation().x(), 10.0 * std::cos(0.1), 1e-3) << "forward is +x in the LiDAR frame";
  EXPECT_NEAR(last.translation().z(), 0.0, 1e-6);
  EXPECT_GT(read_scan(seq.scans.front()).size(), 20000u);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace canyon::sim
