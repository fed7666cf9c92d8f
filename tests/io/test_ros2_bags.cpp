// ROS 2 bags: the real MCAP and sqlite3 files in $CANYON_DATA/ros2_bags (written by third-party libraries from
// the ROS 1 bag's first two rotations) against the values their README gives and the ROS 1 bag itself, and
// the CDR parser on generated messages.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstring>

#include "core/io/detail/pointcloud2.hpp"
#include "core/io/recording.hpp"
#include "core/types/error.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/io/ros2_bag_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;

fs::path data(const std::string& sub) { return test::data_dir() / sub; }

const char* kMcap = "ros2_bags/hdl32_pcap_2scans.mcap";
const char* kZstdMcap = "ros2_bags/hdl32_pcap_1scan_zstd.mcap";
const char* kSqliteBag = "ros2_bags/hdl32_pcap_2scans_sqlite3";
const char* kRos1Bag = "velodyne_reference/bags/hdl32_pcap_lz4.bag";
const char* kFields = "x:F4@0 y:F4@4 z:F4@8 intensity:F4@12 ring:U2@16 time:F4@18";

uint32_t bits(float v) {
  uint32_t u;
  std::memcpy(&u, &v, 4);
  return u;
}

// The README's first 3 points of each message: x y z intensity and time as raw float bits, and ring.
struct ReadmePoint {
  uint32_t x, y, z, intensity, time;
  uint16_t ring;
};
const ReadmePoint kFirstPoints[2][3] = {{{0x407a22ce, 0xbc061d48, 0xc01457d5, 0x40e00000, 0x38c14606, 0},
                                         {0x4184c38a, 0xbd0e5dec, 0xc02e7fad, 0x40800000, 0x38c27b43, 16},
                                         {0x4085934d, 0xbc0f3cb6, 0xc0161a33, 0x40400000, 0x38c3b080, 1}},
                                        {{0x407b58db, 0xbbf7111a, 0xc0150fb2, 0x40e00000, 0x39719787, 0},
                                         {0x418606e5, 0xbd03be9a, 0xc03028ab, 0x40800000, 0x397231e1, 16},
                                         {0x40866992, 0xbc041f99, 0xc0170af7, 0x40400000, 0x3972ccc4, 1}}};
const double kStamps[2] = {1355263365.0 + 412410000 * 1e-9, 1355263365.0 + 497566000 * 1e-9};
const std::size_t kPoints[2] = {43908, 44152};

void expect_readme_points(const PointCloud& cloud, std::size_t message) {
  ASSERT_TRUE(cloud.has_intensity() && cloud.has_ring() && cloud.has_time());
  for (std::size_t k = 0; k < 3; ++k) {
    const ReadmePoint& p = kFirstPoints[message][k];
    SCOPED_TRACE("message " + std::to_string(message) + ", point " + std::to_string(k));
    EXPECT_EQ(bits(cloud.points[k].x), p.x);
    EXPECT_EQ(bits(cloud.points[k].y), p.y);
    EXPECT_EQ(bits(cloud.points[k].z), p.z);
    EXPECT_EQ(bits(cloud.intensity[k]), p.intensity);
    EXPECT_EQ(cloud.ring[k], p.ring);
    EXPECT_EQ(bits(cloud.time[k]), p.time);
  }
}

#define REQUIRE_ROS2_BAGS()          \
  do {                               \
    CANYON_REQUIRE_DATA(kMcap);      \
    CANYON_REQUIRE_DATA(kZstdMcap);  \
    CANYON_REQUIRE_DATA(kSqliteBag); \
  } while (0)

TEST(Ros2Bags, TheThreeFilesGiveTheReadmesMessages) {
  REQUIRE_ROS2_BAGS();
  const auto mcap = open_recording(data(kMcap));
  const auto zstd = open_recording(data(kZstdMcap));
  const auto sqlite = open_recording(data(kSqliteBag));
  ASSERT_EQ(mcap->size(), 2u);
  ASSERT_EQ(sqlite->size(), 2u);
  ASSERT_EQ(zstd->size(), 1u);
  for (const Recording* r : {mcap.get(), zstd.get(), sqlite.get()}) {
    SCOPED_TRACE(r->path().string());
    EXPECT_TRUE(r->warnings().empty());
    for (std::size_t i = 0; i < r->size(); ++i) {
      EXPECT_EQ(r->stamps()[i], kStamps[i]);
      ScanReadReport report;
      const PointCloud cloud = r->read(i, &report);
      EXPECT_EQ(report.points_in_file, kPoints[i]);
      EXPECT_FALSE(report.has_absolute_time);  // time is seconds from the stamp
      expect_readme_points(cloud, i);
    }
  }
  // Every field of every point decoded, so equal clouds mean equal point data.
  test::expect_same_cloud(mcap->read(0), zstd->read(0));
  test::expect_same_cloud(mcap->read(0), sqlite->read(0));
  test::expect_same_cloud(mcap->read(1), sqlite->read(1));
  RecordingOptions record_stamps;
  record_stamps.record_stamps = true;  // logTime and the sqlite timestamp equal the header stamp here
  EXPECT_EQ(open_recording(data(kMcap), record_stamps)->stamps(), mcap->stamps());
  EXPECT_EQ(open_recording(data(kSqliteBag), record_stamps)->stamps(), sqlite->stamps());
}

TEST(Ros2Bags, TheRealFilesHoldTheRos1BagsPointsBitForBit) {
  REQUIRE_ROS2_BAGS();
  CANYON_REQUIRE_DATA(kRos1Bag);
  const auto ros1 = open_recording(data(kRos1Bag));
  const auto mcap = open_recording(data(kMcap));
  const auto sqlite = open_recording(data(kSqliteBag));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(mcap->stamps()[i], ros1->stamps()[i], 1e-6);
    const PointCloud reference = ros1->read(i);
    test::expect_same_cloud(reference, mcap->read(i));
    test::expect_same_cloud(reference, sqlite->read(i));
  }
}

// The CDR of message 0 as the sqlite bag stores it, parsed at the message level.
TEST(Ros2Bags, TheRealMessageHasTheReadmesLayoutAndByteOffsets) {
  REQUIRE_ROS2_BAGS();
  sqlite3* db = nullptr;
  const fs::path db3 = data(kSqliteBag) / "hdl32_pcap_2scans_sqlite3_0.db3";
  ASSERT_EQ(sqlite3_open_v2(("file:" + db3.string() + "?immutable=1").c_str(), &db,
                            SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr),
            SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT data FROM messages ORDER BY timestamp LIMIT 1", -1, &st, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  const std::string cdr(static_cast<const char*>(sqlite3_column_blob(st, 0)), sqlite3_column_bytes(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(db);

  ASSERT_EQ(cdr.size(), 966169u);
  const io_detail::PointCloud2Msg m = io_detail::parse_cdr_pointcloud2(cdr, "message 0");
  EXPECT_EQ(m.stamp_sec, 1355263365u);
  EXPECT_EQ(m.stamp_nsec, 412410000u);
  EXPECT_EQ(m.frame_id, "velodyne");
  EXPECT_EQ(m.height, 1u);
  EXPECT_EQ(m.width, 43908u);
  EXPECT_EQ(io_detail::describe_fields(m), kFields);
  for (const auto& f : m.fields) EXPECT_EQ(f.count, 1u) << f.name;
  EXPECT_FALSE(m.is_bigendian);
  EXPECT_EQ(m.point_step, 22u);
  EXPECT_EQ(m.row_step, 965976u);
  EXPECT_EQ(reinterpret_cast<const char*>(m.data) - cdr.data(), 192);
  EXPECT_EQ(m.data_size, 965976u);
  EXPECT_TRUE(m.is_dense);
  for (std::size_t k = 0; k < 3; ++k) {  // time at byte 18 of each point, not 4-byte aligned
    uint32_t time = 0;
    std::memcpy(&time, m.data + 22 * k + 18, 4);
    EXPECT_EQ(time, kFirstPoints[0][k].time) << "point " << k;
  }
  // The uncompressed MCAP holds the same CDR bytes.
  EXPECT_NE(test::read_file(data(kMcap)).find(cdr), std::string::npos);
}

TEST(Ros2Bags, InspectListsTheTopicItsFieldsAndCounts) {
  REQUIRE_ROS2_BAGS();
  const struct {
    const char* file;
    const char* format;
    std::size_t messages;
  } cases[] = {{kMcap, "MCAP (uncompressed chunks)", 2},
               {kZstdMcap, "MCAP (zstd chunks)", 1},
               {kSqliteBag, "rosbag2 sqlite3", 2}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const RecordingSummary s = inspect_recording(data(c.file));
    EXPECT_EQ(s.format, c.format);
    EXPECT_GT(s.bytes, 600000u);
    EXPECT_TRUE(s.notes.empty()) << s.notes.front();
    ASSERT_EQ(s.topics.size(), 1u);
    const TopicSummary& t = s.topics[0];
    EXPECT_EQ(t.name, "/velodyne_points");
    EXPECT_EQ(t.type, "sensor_msgs/msg/PointCloud2");
    EXPECT_EQ(t.messages, c.messages);
    EXPECT_EQ(t.first_stamp, kStamps[0]);
    EXPECT_EQ(t.last_stamp, kStamps[c.messages - 1]);
    EXPECT_EQ(t.fields, kFields);
    EXPECT_EQ(t.points_first, 43908u);
    EXPECT_EQ(open_recording(data(c.file))->summary().format, s.format);
  }
}

TEST(Ros2Bags, ACutRealMcapKeepsTheMessagesBeforeTheCut) {
  REQUIRE_ROS2_BAGS();
  const std::string bytes = test::read_file(data(kMcap));
  const fs::path dir = test::temp_dir("ros2_cut");
  test::write_file(dir / "cut.mcap", bytes.substr(0, 1500000));  // inside message 1 of the one chunk
  const auto cut = open_recording(dir / "cut.mcap");
  ASSERT_EQ(cut->size(), 1u);
  EXPECT_EQ(cut->stamps()[0], kStamps[0]);
  ASSERT_EQ(cut->warnings().size(), 1u);
  EXPECT_NE(cut->warnings()[0].find("cut.mcap: cut off at byte 1500000"), std::string::npos) << cut->warnings()[0];
  test::expect_same_cloud(open_recording(data(kMcap))->read(0), cut->read(0));
  // Cut where its summary starts (byte 1940887, as its footer says): the data whole, read by walking it.
  test::write_file(dir / "no_summary.mcap", bytes.substr(0, 1940887));
  const auto walked = open_recording(dir / "no_summary.mcap");
  ASSERT_EQ(walked->size(), 2u);
  EXPECT_TRUE(walked->warnings().empty());
  test::expect_same_cloud(open_recording(data(kMcap))->read(1), walked->read(1));
  EXPECT_NE(inspect_recording(dir / "no_summary.mcap").notes.at(0).find("no footer"), std::string::npos);
}

// rosbag2 writes MCAP by default: a bag directory whose metadata.yaml says storage_identifier mcap.
TEST(Ros2Bags, AnMcapRosbag2DirectoryReadsAsItsFile) {
  REQUIRE_ROS2_BAGS();
  const fs::path dir = test::temp_dir("ros2_mcap_dir");
  fs::copy_file(data(kMcap), dir / "bag_0.mcap");
  test::write_file(dir / "metadata.yaml", test::rosbag2_metadata("mcap", {"bag_0.mcap"}));
  ASSERT_TRUE(is_recording(dir));
  const auto bag = open_recording(dir);
  ASSERT_EQ(bag->size(), 2u);
  EXPECT_EQ(bag->stamps()[1], kStamps[1]);
  test::expect_same_cloud(open_recording(data(kMcap))->read(1), bag->read(1));
  EXPECT_NE(bag->frame_name(1).find(dir.string() + ", topic /velodyne_points, message 1"), std::string::npos);
  EXPECT_EQ(inspect_recording(dir).format, "MCAP (uncompressed chunks)");
}

TEST(Cdr, EveryMemberIsReadAtItsAlignedOffset) {
  test::Cloud2 c = test::velodyne_cloud(3, 1700000000, 250000000);
  c.frame_id = "lidar_top";  // a length that leaves height unaligned unless padded
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big ? "big-endian CDR" : "little-endian CDR");
    const std::string cdr = test::encode_cdr(c, big);
    const io_detail::PointCloud2Msg m = io_detail::parse_cdr_pointcloud2(cdr, "msg");
    EXPECT_EQ(m.stamp_sec, 1700000000u);
    EXPECT_EQ(m.stamp_nsec, 250000000u);
    EXPECT_EQ(m.frame_id, "lidar_top");
    EXPECT_EQ(m.height, 1u);
    EXPECT_EQ(m.width, 3u);
    EXPECT_EQ(io_detail::describe_fields(m), kFields);
    EXPECT_EQ(m.point_step, 22u);
    EXPECT_EQ(m.row_step, 66u);
    EXPECT_FALSE(m.is_bigendian);  // the point data's byte order, apart from the CDR's
    EXPECT_TRUE(m.is_dense);
    ASSERT_EQ(m.data_size, c.data.size());
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.data), m.data_size), c.data);
    ScanReadReport report;
    test::expect_velodyne_cloud(io_detail::decode_pointcloud2(m, "msg", report), 3);
  }
}

TEST(Cdr, EveryCutOfAMessageIsAnInputErrorNamingIt) {
  const std::string cdr = test::encode_cdr(test::velodyne_cloud(2, 1, 2));
  for (std::size_t n = 0; n < cdr.size(); ++n) {
    EXPECT_INPUT_ERROR([&] { io_detail::parse_cdr_pointcloud2(cdr.substr(0, n), "bag.mcap, topic /p, message 7"); },
                       "bag.mcap, topic /p, message 7");
  }
}

TEST(Cdr, LengthsBeyondTheMessageAndOtherEncodingsAreRefused) {
  test::Cloud2 c = test::velodyne_cloud(2, 1, 2);
  std::string cdr = test::encode_cdr(c);
  const std::size_t count_at = cdr.find(std::string("\x06\0\0\0\x02\0\0\0x", 9));  // field count, first name
  ASSERT_NE(count_at, std::string::npos);
  std::string many_fields = cdr;
  many_fields[count_at + 3] = '\x40';
  EXPECT_INPUT_ERROR([&] { io_detail::parse_cdr_pointcloud2(many_fields, "m"); }, "fields sequence", "elements");
  std::string long_data = cdr;
  const std::size_t data_length_at = cdr.size() - 1 - c.data.size() - 4;
  long_data[data_length_at + 2] = '\x01';
  EXPECT_INPUT_ERROR([&] { io_detail::parse_cdr_pointcloud2(long_data, "m"); }, "data sequence");
  std::string parameter_list = cdr;
  parameter_list[1] = '\x03';  // PL_CDR_LE
  EXPECT_INPUT_ERROR([&] { io_detail::parse_cdr_pointcloud2(parameter_list, "m"); }, "not plain CDR");
  c.sec = -5;
  EXPECT_INPUT_ERROR([&] { io_detail::parse_cdr_pointcloud2(test::encode_cdr(c), "m"); }, "negative");
}

}  // namespace
}  // namespace canyon
