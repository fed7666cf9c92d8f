// Sequences on disk, generated per test: where the scans are, their order, their stamps, their ground truth.
#include <gtest/gtest.h>

#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/io/trajectory_io.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;

void write_scans(const fs::path& dir, const std::vector<std::string>& names) {
  fs::create_directories(dir);
  for (const auto& name : names) write_scan(dir / name, test::make_cloud(5));
}

std::vector<std::string> names_of(const Sequence& seq) {
  std::vector<std::string> names;
  for (const auto& s : seq.scans) names.push_back(s.filename().string());
  return names;
}

std::string kitti_poses(std::size_t n) {
  std::string text;
  for (std::size_t i = 0; i < n; ++i) text += "1 0 0 " + std::to_string(i) + " 0 1 0 0 0 0 1 0\n";
  return text;
}

TEST(NaturalLess, DigitRunsCompareAsNumbers) {
  EXPECT_TRUE(natural_less("scan2.pcd", "scan10.pcd"));
  EXPECT_FALSE(natural_less("scan10.pcd", "scan2.pcd"));
  EXPECT_TRUE(natural_less("a2b9", "a10b1"));
  EXPECT_TRUE(natural_less("000009.bin", "000010.bin"));
  EXPECT_TRUE(natural_less("abc", "abd"));
  EXPECT_TRUE(natural_less("abc", "abc1"));
  EXPECT_TRUE(natural_less("99999999999999999999998", "99999999999999999999999"));  // beyond 64 bits
  EXPECT_FALSE(natural_less("same", "same"));
  // Equal as numbers but different text: still a strict order.
  EXPECT_NE(natural_less("x01", "x1"), natural_less("x1", "x01"));
}

TEST(Sequence, NaturalOrderAndPeriodStamps) {
  const auto dir = test::temp_dir("io_seq_period");
  write_scans(dir, {"scan10.pcd", "scan2.pcd", "scan1.pcd"});
  test::write_file(dir / "notes.txt", "not a scan");
  const Sequence seq = open_sequence(dir, 0.05);
  EXPECT_EQ(names_of(seq), (std::vector<std::string>{"scan1.pcd", "scan2.pcd", "scan10.pcd"}));
  EXPECT_EQ(seq.stamp_source, "period");
  EXPECT_EQ(seq.stamps, (std::vector<double>{0.0, 0.05, 0.1}));
  EXPECT_EQ(seq.root, dir);
  EXPECT_FALSE(seq.ground_truth);
  EXPECT_FALSE(seq.factors_csv);
}

TEST(Sequence, StampsFromTimesTxt) {
  const auto dir = test::temp_dir("io_seq_times");
  write_scans(dir / "velodyne", {"000000.bin", "000001.bin", "000002.bin"});
  test::write_file(dir / "times.txt", "0.000000e+00\n1.036602e-01\n\n2.073230e-01\n");
  const Sequence seq = open_sequence(dir);
  EXPECT_EQ(seq.stamp_source, "times.txt");
  EXPECT_EQ(seq.stamps, (std::vector<double>{0.0, 0.1036602, 0.207323}));
  EXPECT_EQ(seq.scans[0], dir / "velodyne" / "000000.bin");

  test::write_file(dir / "times.txt", "0.0\n0.1\n");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "times.txt", "2 stamps for 3 scans");
  test::write_file(dir / "times.txt", "0.0\n0.2\n0.1\n");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "times.txt", "line 3: stamp not after the previous one");
  test::write_file(dir / "times.txt", "0.0\nzero\n0.1\n");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "times.txt", "line 2: expected one stamp");
}

TEST(Sequence, StampsFromNanosecondNames) {
  const auto dir = test::temp_dir("io_seq_ns");
  write_scans(dir / "scans", {"1673400472138016708.pcd", "1673400472038016708.pcd", "1673400472238016708.pcd"});
  const Sequence seq = open_sequence(dir);
  EXPECT_EQ(seq.stamp_source, "file names (ns)");
  ASSERT_EQ(seq.stamps.size(), 3u);
  EXPECT_EQ(seq.scans[0].filename(), "1673400472038016708.pcd");
  EXPECT_NEAR(seq.stamps[0], 1673400472.038016708, 1e-6);
  EXPECT_NEAR(seq.stamps[2] - seq.stamps[0], 0.2, 1e-6);
}

TEST(Sequence, ShortDigitNamesAreIndicesNotStamps) {
  const auto dir = test::temp_dir("io_seq_short");
  write_scans(dir, {"123456789012345.pcd", "123456789012346.pcd"});  // 15 digits
  EXPECT_EQ(open_sequence(dir).stamp_source, "period");
}

TEST(Sequence, StampsFromSecondNamesInTimeOrder) {
  const auto dir = test::temp_dir("io_seq_s");
  write_scans(dir, {"100.5.ply", "100.25.ply", "100.75.ply"});
  const Sequence seq = open_sequence(dir);
  EXPECT_EQ(seq.stamp_source, "file names (s)");
  EXPECT_EQ(seq.stamps, (std::vector<double>{100.25, 100.5, 100.75}));
  EXPECT_EQ(names_of(seq), (std::vector<std::string>{"100.25.ply", "100.5.ply", "100.75.ply"}));
}

TEST(Sequence, ScanSubdirectoriesComeBeforeTheRoot) {
  const auto dir = test::temp_dir("io_seq_subdir");
  write_scans(dir, {"map.pcd"});
  write_scans(dir / "velodyne", {"0.bin", "1.bin"});
  EXPECT_EQ(names_of(open_sequence(dir)), (std::vector<std::string>{"0.bin", "1.bin"}));
  write_scans(dir / "scans", {"a.pcd"});
  EXPECT_EQ(names_of(open_sequence(dir)), (std::vector<std::string>{"a.pcd"}));
}

TEST(Sequence, KittiGroundTruthTakesTheScanStamps) {
  const auto dir = test::temp_dir("io_seq_gt");
  write_scans(dir, {"0.pcd", "1.pcd", "2.pcd"});
  test::write_file(dir / "groundtruth_kitti.txt", kitti_poses(3));
  test::write_file(dir / "factors.csv", "frame\n");
  const Sequence seq = open_sequence(dir, 0.2);
  ASSERT_TRUE(seq.ground_truth);
  EXPECT_EQ(seq.ground_truth->stamps, seq.stamps);
  EXPECT_EQ(seq.ground_truth->poses[2].translation().x(), 2.0);
  ASSERT_TRUE(seq.factors_csv);
  EXPECT_EQ(*seq.factors_csv, dir / "factors.csv");

  test::write_file(dir / "groundtruth_kitti.txt", kitti_poses(4));
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "groundtruth_kitti.txt", "4 poses for 3 scans");
  test::write_file(dir / "groundtruth_kitti.txt", "1 0 0\n");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "groundtruth_kitti.txt", "line 1: expected 12 numbers");
}

TEST(Sequence, TumGroundTruthKeepsItsOwnStamps) {
  const auto dir = test::temp_dir("io_seq_tum");
  write_scans(dir, {"0.pcd", "1.pcd"});
  test::write_file(dir / "groundtruth_tum.txt", "# stamp x y z qx qy qz qw\n5.0 1 2 3 0 0 0 1\n5.1 1 2 3 0 0 0 1\n");
  const Sequence seq = open_sequence(dir);
  ASSERT_TRUE(seq.ground_truth);
  EXPECT_EQ(seq.ground_truth->stamps, (std::vector<double>{5.0, 5.1}));
  test::write_file(dir / "groundtruth_tum.txt", "5.0 1 2 3 0 0 0 1\n");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "groundtruth_tum.txt", "1 poses for 2 scans");
}

TEST(Sequence, ClearErrors) {
  const auto dir = test::temp_dir("io_seq_errors");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir / "absent"); }, "absent", "no such directory");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, dir.string(), "no scan files");
  write_scans(dir, {"0.pcd", "1.bin"});
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "scans of two formats");
  fs::remove(dir / "1.bin");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir, 0.0); }, "period must be positive");
  write_scans(dir, {"1.0.pcd", "1.00.pcd"});
  fs::remove(dir / "0.pcd");
  EXPECT_INPUT_ERROR([&] { open_sequence(dir); }, "two scans share the stamp");
}

}  // namespace
}  // namespace canyon
