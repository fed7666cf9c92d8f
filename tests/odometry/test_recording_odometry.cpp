// Odometry straight from a recording is the odometry of the same scans from files: the real HDL-32E pair as a
// ROS 1 bag and as PCD files gives the same poses, and the bag's per-point times reach --deskew.
#include <gtest/gtest.h>

#include "core/io/sequence.hpp"
#include "core/odometry/run_sequence.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

const char* kPairBag = "velodyne_reference/bags/hdl32_pair.bag";
const char* kPcapBag = "velodyne_reference/bags/hdl32_pcap_lz4.bag";

OdometryParams gicp() {
  OdometryParams p;
  p.method = "gicp";
  return p;
}

TEST(RecordingOdometry, PairBagGivesThePosesOfThePcdDirectory) {
  CANYON_REQUIRE_DATA(kPairBag);
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  const Sequence bag = open_sequence(test::data_dir() / kPairBag);
  const Sequence pcd = open_sequence(test::data_dir() / "fast_gicp_pair");
  ASSERT_EQ(bag.size(), 2u);
  ASSERT_EQ(pcd.size(), 2u);
  EXPECT_EQ(bag.stamp_source, "message stamps");
  // Both step 0.1 s: the directory's period and the bag's header stamps.
  EXPECT_NEAR(bag.stamps[1] - bag.stamps[0], pcd.stamps[1] - pcd.stamps[0], 1e-6);
  cpu::CpuBackend backend(2);
  const SequenceRun from_bag = run_sequence(bag, backend, gicp(), {});
  const SequenceRun from_pcd = run_sequence(pcd, backend, gicp(), {});
  ASSERT_EQ(from_bag.trajectory.size(), 2u);
  ASSERT_EQ(from_pcd.trajectory.size(), 2u);
  EXPECT_EQ(from_bag.dropped_points, from_pcd.dropped_points);
  EXPECT_TRUE(from_bag.trajectory.poses[1].matrix() == from_pcd.trajectory.poses[1].matrix())
      << from_bag.trajectory.poses[1].matrix() << "\nvs\n"
      << from_pcd.trajectory.poses[1].matrix();
  EXPECT_GT(from_bag.trajectory.poses[1].translation().norm(), 0.3);  // the pair is ~0.5 m apart
}

TEST(RecordingOdometry, DeskewUsesTheBagsPointTimes) {
  CANYON_REQUIRE_DATA(kPcapBag);
  const Sequence bag = open_sequence(test::data_dir() / kPcapBag);
  ASSERT_EQ(bag.size(), 5u);
  ASSERT_TRUE(bag.read(0).has_time());
  cpu::CpuBackend backend(2);
  OdometryParams plain = gicp(), deskewed = gicp();
  deskewed.deskew = true;
  const SequenceRun a = run_sequence(bag, backend, plain, {});
  const SequenceRun b = run_sequence(bag, backend, deskewed, {});
  ASSERT_EQ(a.trajectory.size(), 5u);
  ASSERT_EQ(b.trajectory.size(), 5u);
  // Scans without per-point times are left as they are by --deskew: the poses move only if the times arrived.
  EXPECT_FALSE(a.trajectory.poses[4].matrix() == b.trajectory.poses[4].matrix());
}

// The lz4 bag holds an independent decoder's frames of hdl32_example.pcap, stamped with the capture time of each
// frame's first packet: canyon's own decode of the pcap cuts the same rotations at the same stamps, and the two
// runs of the odometry agree to the decoders' documented differences.
TEST(RecordingOdometry, ThePcapAndTheBagOfItsDecodeGiveTheSameFramesAndMotion) {
  CANYON_REQUIRE_DATA(kPcapBag);
  CANYON_REQUIRE_DATA("velodyne_ouster_pcaps/hdl32_example.pcap");
  const Sequence bag = open_sequence(test::data_dir() / kPcapBag);
  const Sequence pcap = open_sequence(test::data_dir() / "velodyne_ouster_pcaps/hdl32_example.pcap");
  ASSERT_EQ(pcap.size(), bag.size());
  for (std::size_t i = 0; i < bag.size(); ++i) {
    EXPECT_NEAR(pcap.stamps[i], bag.stamps[i], 1e-6) << "frame " << i;
    EXPECT_EQ(pcap.read(i).size(), bag.read(i).size()) << "frame " << i;
  }
  cpu::CpuBackend backend(2);
  const SequenceRun a = run_sequence(bag, backend, gicp(), {});
  const SequenceRun b = run_sequence(pcap, backend, gicp(), {});
  const Eigen::Isometry3d end_a = a.trajectory.poses.back(), end_b = b.trajectory.poses.back();
  EXPECT_GT(end_a.translation().norm(), 4.0);  // ~1.2 m a frame
  EXPECT_LT((end_a.translation() - end_b.translation()).norm(), 0.05);
}

}  // namespace
}  // namespace canyon
