// rosbag2 sqlite3 bags made with libsqlite3 at test time: lone .db3 files, bag directories of split files,
// per-message zstd, an MCAP-storage directory, and the ways a bag directory goes bad.
#include <gtest/gtest.h>

#include "core/io/recording.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/io/ros2_bag_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;
using test::DbMessage;
using test::DbTopic;

constexpr int64_t kStart = 1700000000000000000;  // ns
constexpr int64_t kPeriod = 100000000;

uint32_t points_of(std::size_t i) { return static_cast<uint32_t>(20 + i); }

// Message i: points_of(i) points, its header stamp 1 ms before its receive time.
DbMessage cloud_row(std::size_t i, int64_t topic_id = 1, bool zstd = false) {
  const int64_t received = kStart + int64_t(i) * kPeriod, stamp = received - 1000000;
  const std::string cdr =
      test::encode_cdr(test::velodyne_cloud(points_of(i), int32_t(stamp / 1000000000), uint32_t(stamp % 1000000000)));
  return {topic_id, received, zstd ? test::zstd_compress(cdr) : cdr};
}

void expect_the_messages(const Recording& r, std::size_t n) {
  ASSERT_EQ(r.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(r.stamps()[i], 1700000000.0 + double(i) * 0.1 - 0.001, 1e-6);
    test::expect_velodyne_cloud(r.read(i), points_of(i));
  }
}

const std::vector<DbTopic> kTopics = {{1, "/points"}, {2, "/imu", "sensor_msgs/msg/Imu"}};

TEST(Rosbag2Sqlite, ALoneDb3IsReadInReceiveOrder) {
  const fs::path db3 = test::temp_dir("db3") / "bag_0.db3";
  test::write_db3(db3, kTopics, {cloud_row(2), {2, kStart, "imu"}, cloud_row(0), cloud_row(1)});
  ASSERT_TRUE(is_recording(db3));
  const auto r = open_recording(db3);
  expect_the_messages(*r, 3);
  EXPECT_TRUE(r->warnings().empty());
  EXPECT_EQ(r->frame_name(2), db3.string() + ", topic /points, message 2");
  RecordingOptions options;
  options.record_stamps = true;
  EXPECT_NEAR(open_recording(db3, options)->stamps()[2], 1700000000.2, 1e-6);
  const RecordingSummary s = inspect_recording(db3);
  EXPECT_EQ(s.format, "rosbag2 sqlite3");
  ASSERT_EQ(s.topics.size(), 2u);
  EXPECT_EQ(s.topics[0].name, "/points");
  EXPECT_EQ(s.topics[0].messages, 3u);
  EXPECT_NEAR(s.topics[0].first_stamp, 1700000000.0, 1e-6);
  EXPECT_NEAR(s.topics[0].last_stamp, 1700000000.2, 1e-6);
  EXPECT_EQ(s.topics[0].fields, "x:F4@0 y:F4@4 z:F4@8 intensity:F4@12 ring:U2@16 time:F4@18");
  EXPECT_EQ(s.topics[0].points_first, points_of(0));
  EXPECT_EQ(s.topics[1].type, "sensor_msgs/msg/Imu");
  EXPECT_EQ(s.topics[1].fields, "");
}

TEST(Rosbag2Sqlite, ABagStillBeingRecordedInWalModeIsReadWhole) {
  const fs::path db3 = test::temp_dir("db3_wal") / "live.db3";
  const auto recorder = test::write_db3_still_recording(db3, kTopics, {cloud_row(0), cloud_row(1), cloud_row(2)});
  ASSERT_TRUE(fs::exists(db3.string() + "-wal"));
  expect_the_messages(*open_recording(db3), 3);
}

TEST(Rosbag2Sqlite, ABagDirectoryOfSplitFilesReadsAsOne) {
  const fs::path dir = test::temp_dir("rosbag2_split");
  test::write_db3(dir / "bag_0.db3", kTopics, {cloud_row(0), cloud_row(1)});
  // Topic ids are per file: the second file numbers /points 2.
  test::write_db3(dir / "bag_1.db3", {{1, "/imu", "sensor_msgs/msg/Imu"}, {2, "/points"}},
                  {cloud_row(3, 2), cloud_row(2, 2)});
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("sqlite3", {"bag_0.db3", "bag_1.db3"}));
  ASSERT_TRUE(is_recording(dir));
  const auto r = open_recording(dir);
  expect_the_messages(*r, 4);
  EXPECT_EQ(r->frame_name(3), dir.string() + ", topic /points, message 3");
  const RecordingSummary s = r->summary();
  ASSERT_EQ(s.topics.size(), 2u);
  EXPECT_EQ(s.topics[0].messages, 4u);
  EXPECT_NEAR(s.topics[0].last_stamp, 1700000000.3, 1e-6);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0], "2 .db3 files");
}

TEST(Rosbag2Sqlite, MessagesCompressedOneByOneWithZstd) {
  const fs::path dir = test::temp_dir("rosbag2_zstd");
  test::write_db3(dir / "bag_0.db3", kTopics, {cloud_row(0, 1, true), cloud_row(1, 1, true)});
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("sqlite3", {"bag_0.db3"}, "MESSAGE"));
  expect_the_messages(*open_recording(dir), 2);
  EXPECT_EQ(inspect_recording(dir).format, "rosbag2 sqlite3 (zstd messages)");
  // Without metadata.yaml nothing says so, but a zstd frame is told by its magic.
  expect_the_messages(*open_recording(dir / "bag_0.db3"), 2);
}

TEST(Rosbag2Sqlite, AnMcapStorageDirectoryGoesToTheMcapReader) {
  const fs::path dir = test::temp_dir("rosbag2_mcap");
  std::vector<test::McapMessage> messages;
  for (std::size_t i = 0; i < 3; ++i) {
    const DbMessage row = cloud_row(i, 1, true);  // per-message zstd inside MCAP storage
    messages.push_back({1, uint64_t(row.timestamp), row.data});
  }
  test::write_file(dir / "bag_0.mcap", test::write_mcap({test::McapTopic{}}, messages, {"", true, 2, true}).bytes);
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("mcap", {"bag_0.mcap"}, "message"));
  expect_the_messages(*open_recording(dir), 3);
  EXPECT_EQ(inspect_recording(dir).format, "MCAP (uncompressed chunks, zstd messages)");
}

TEST(Rosbag2Sqlite, BadBagsAreErrorsNamingTheFile) {
  const fs::path dir = test::temp_dir("rosbag2_bad");
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("sqlite3", {"bag_0.db3"}));
  EXPECT_INPUT_ERROR([&] { open_recording(dir); }, (dir / "bag_0.db3").string(), "missing", "metadata.yaml");
  test::write_file(dir / "bag_0.db3", "SQLite format 2? no, just text that is long enough to look like a header...");
  EXPECT_INPUT_ERROR([&] { open_recording(dir); }, "bag_0.db3", "not an sqlite3 database");
  fs::remove(dir / "bag_0.db3");
  test::write_db3(dir / "bag_0.db3", {}, {});
  EXPECT_INPUT_ERROR([&] { open_recording(dir); }, dir.string(), "no sensor_msgs/PointCloud2 topic");
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("sqlite3", {"bag_0.db3"}, "FILE"));
  EXPECT_INPUT_ERROR([&] { open_recording(dir); }, dir.string(), "compression_mode FILE");
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("leveldb", {"bag_0.db3"}));
  EXPECT_INPUT_ERROR([&] { open_recording(dir); }, "metadata.yaml", "storage 'leveldb'");
  test::write_file(dir / "metadata.yaml", "rosbag2_bagfile_information: [unclosed");
  EXPECT_INPUT_ERROR([&] { open_recording(dir); }, "metadata.yaml", "YAML");
}

TEST(Rosbag2Sqlite, MessageErrorsNameTheMessage) {
  const fs::path db3 = test::temp_dir("db3_bad") / "bag.db3";
  DbMessage cut = cloud_row(1);
  cut.data.resize(cut.data.size() / 2);
  const std::vector<DbTopic> topics = {{1, "/points"}, {2, "/other", "sensor_msgs/msg/PointCloud2", "ros1"}};
  test::write_db3(db3, topics, {cloud_row(0), cut, cloud_row(2)});
  RecordingOptions options;
  options.topic = "/points";
  const auto r = open_recording(db3, options);
  EXPECT_NO_THROW(r->read(2));
  EXPECT_INPUT_ERROR([&] { r->read(1); }, "bag.db3, topic /points, message 1", "data sequence");
  options.topic = "/other";
  EXPECT_INPUT_ERROR([&] { open_recording(db3, options); }, "bag.db3", "topic /other", "'ros1'");
}

}  // namespace
}  // namespace canyon
