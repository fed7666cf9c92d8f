// The canyon program on recordings: inspect says what a bag holds, odometry and register read bags directly,
// and a bag cut off mid-write or corrupt is reported with its file named.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

using test::Cli;
using test::contains;
using test::run_canyon;

const char* kPairBag = "velodyne_reference/bags/hdl32_pair.bag";
const char* kPcapBag = "velodyne_reference/bags/hdl32_pcap_lz4.bag";

std::string data(const char* sub) { return (test::data_dir() / sub).string(); }

TEST_F(Cli, InspectListsTopicsFieldsAndRate) {
  CANYON_REQUIRE_DATA(kPcapBag);
  const auto r = run_canyon("inspect " + data(kPcapBag));
  ASSERT_EQ(r.exit_code(), 0) << r.output;
  EXPECT_TRUE(contains(r.output, "ROS 1 bag (lz4 chunks)")) << r.output;
  EXPECT_TRUE(contains(r.output, "/velodyne_points  sensor_msgs/PointCloud2")) << r.output;
  EXPECT_TRUE(contains(r.output, "5 messages over 0.341 s")) << r.output;
  EXPECT_TRUE(contains(r.output, "11.73 Hz")) << r.output;
  EXPECT_TRUE(contains(r.output, "ring:U2@16 time:F4@18")) << r.output;
  const auto j = run_canyon("inspect --json " + data(kPcapBag));
  ASSERT_EQ(j.exit_code(), 0) << j.output;
  const nlohmann::json s = nlohmann::json::parse(j.output);
  EXPECT_EQ(s["topics"][0]["messages"], 5);
  EXPECT_EQ(s["topics"][0]["points_first"], 43908);
}

TEST_F(Cli, InspectDescribesAScanDirectory) {
  CANYON_REQUIRE_DATA("kitti_hdl64_seq8");
  const auto r = run_canyon("inspect " + data("kitti_hdl64_seq8"));
  ASSERT_EQ(r.exit_code(), 0) << r.output;
  EXPECT_TRUE(contains(r.output, "directory of .bin scans")) << r.output;
  EXPECT_TRUE(contains(r.output, "8 scans")) << r.output;
}

TEST_F(Cli, OdometryAndRegisterReadTheBag) {
  CANYON_REQUIRE_DATA(kPairBag);
  const auto out = test::temp_dir("cli_bag_odometry");
  const auto r = run_canyon("odometry " + data(kPairBag) + " --backend cpu --method gicp -o " + out.string());
  ASSERT_EQ(r.exit_code(), 0) << r.output;
  std::ifstream tum(out / "poses_tum.txt");
  std::string first;
  std::getline(tum, first);
  EXPECT_EQ(first.rfind("1600000000 ", 0), 0u) << first;  // the header stamps
  const auto reg = run_canyon("register " + data(kPairBag) + " --backend cpu --method gicp --json");
  ASSERT_EQ(reg.exit_code(), 0) << reg.output;
  const auto pcd = run_canyon("register " + data("fast_gicp_pair/251370668.pcd") + " " +
                              data("fast_gicp_pair/251371071.pcd") + " --backend cpu --method gicp --json");
  const auto json_of = [](const std::string& output) { return nlohmann::json::parse(output.substr(output.find('{'))); };
  EXPECT_EQ(json_of(reg.output)["T_target_source"], json_of(pcd.output)["T_target_source"]);
  const auto bad = run_canyon("register " + data(kPairBag) + " --frames 0 7 --backend cpu");
  EXPECT_EQ(bad.exit_code(), 1);
  EXPECT_TRUE(contains(bad.output, "hdl32_pair.bag: no frame 7: the recording holds 2")) << bad.output;
}

TEST_F(Cli, ABagCutOffMidWriteRunsOnWhatItHoldsWithAWarning) {
  CANYON_REQUIRE_DATA(kPcapBag);
  const auto dir = test::temp_dir("cli_bag_cut");
  std::ifstream in(data(kPcapBag), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "cut.bag", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const auto r = run_canyon("odometry " + (dir / "cut.bag").string() + " --backend cpu -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code(), 0) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: file " + (dir / "cut.bag").string() + ": no usable index")) << r.output;
  EXPECT_TRUE(contains(r.output, "ends inside the record at byte")) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.json"));
}

TEST_F(Cli, NotABagFailsNamingTheFile) {
  const auto dir = test::temp_dir("cli_bag_bad");
  std::ofstream(dir / "junk.bag") << "this is not a bag";
  const auto r = run_canyon("odometry " + (dir / "junk.bag").string() + " --backend cpu -o " + (dir / "o").string());
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_TRUE(contains(r.output, "junk.bag")) << r.output;
  const auto topic = run_canyon("inspect " + (dir / "junk.bag").string());
  EXPECT_EQ(topic.exit_code(), 1);
}

TEST_F(Cli, AnUnknownTopicListsTheTopics) {
  CANYON_REQUIRE_DATA(kPairBag);
  const auto dir = test::temp_dir("cli_bag_topic");
  const auto r = run_canyon("odometry " + data(kPairBag) + " --topic /nope --backend cpu -o " + (dir / "o").string());
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_TRUE(contains(r.output, "no topic /nope (topics: /velodyne_points (sensor_msgs/PointCloud2, 2 messages))"))
      << r.output;
}

}  // namespace
}  // namespace canyon
