// ROS 1 bags: the real bags in $CANYON_DATA (written by Debian's rosbag library) against the PCD files and the
// reference decode they were made from, and bags of unusual layouts written by the same library at test time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/io/recording.hpp"
#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;

fs::path data(const std::string& sub) { return test::data_dir() / sub; }

const char* kPairBag = "velodyne_reference/bags/hdl32_pair.bag";
const char* kPcapBag = "velodyne_reference/bags/hdl32_pcap_lz4.bag";

// The reference decode's 28-byte records (velodyne_reference/PROVENANCE.md).
struct ReferencePoint {
  float x, y, z, intensity;
  uint32_t time_ns;
  uint16_t azimuth_cdeg, ring, packet;
  uint8_t block, channel;
};
static_assert(sizeof(ReferencePoint) == 28);

std::vector<ReferencePoint> read_reference(const fs::path& file) {
  const std::string bytes = test::read_file(file);
  std::vector<ReferencePoint> points(bytes.size() / sizeof(ReferencePoint));
  std::memcpy(points.data(), bytes.data(), points.size() * sizeof(ReferencePoint));
  return points;
}

void expect_bit_equal(float a, float b, std::size_t i, const char* what) {
  uint32_t ua, ub;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  ASSERT_EQ(ua, ub) << what << " of point " << i << ": " << a << " vs " << b;
}

TEST(Ros1Bags, PairBagHoldsThePcdScansByteForByte) {
  CANYON_REQUIRE_DATA(kPairBag);
  const auto bag = open_recording(data(kPairBag));
  ASSERT_EQ(bag->size(), 2u);
  EXPECT_EQ(bag->stamps()[0], 1600000000.0);
  EXPECT_NEAR(bag->stamps()[1], 1600000000.1, 1e-6);
  EXPECT_TRUE(bag->warnings().empty());
  const char* pcds[] = {"fast_gicp_pair/251370668.pcd", "fast_gicp_pair/251371071.pcd"};
  for (std::size_t f = 0; f < 2; ++f) {
    ScanReadReport pcd_report, bag_report;
    const PointCloud pcd = read_scan(data(pcds[f]), &pcd_report);
    const PointCloud cloud = bag->read(f, &bag_report);
    EXPECT_EQ(bag_report.points_in_file, pcd_report.points_in_file);
    EXPECT_EQ(bag_report.dropped_nonfinite, pcd_report.dropped_nonfinite);
    EXPECT_EQ(bag_report.dropped_zero, pcd_report.dropped_zero);
    ASSERT_EQ(cloud.size(), pcd.size());
    ASSERT_TRUE(cloud.has_intensity());
    for (std::size_t i = 0; i < pcd.size(); ++i) {
      expect_bit_equal(cloud.points[i].x, pcd.points[i].x, i, "x");
      expect_bit_equal(cloud.points[i].y, pcd.points[i].y, i, "y");
      expect_bit_equal(cloud.points[i].z, pcd.points[i].z, i, "z");
      expect_bit_equal(cloud.intensity[i], pcd.intensity[i], i, "intensity");
    }
  }
}

TEST(Ros1Bags, Lz4BagKeepsRingAndUnalignedTimeOfTheReferenceDecode) {
  CANYON_REQUIRE_DATA(kPcapBag);
  CANYON_REQUIRE_DATA("velodyne_reference/hdl32_example/frame_00.bin");
  const auto bag = open_recording(data(kPcapBag));
  ASSERT_EQ(bag->size(), 5u);
  EXPECT_NEAR(bag->stamps()[0], 1355263365.412410, 1e-6);
  for (std::size_t f = 0; f < 2; ++f) {
    const auto reference =
        read_reference(data("velodyne_reference/hdl32_example/frame_0" + std::to_string(f) + ".bin"));
    const PointCloud cloud = bag->read(f);
    ASSERT_EQ(cloud.size(), reference.size()) << "frame " << f;
    ASSERT_TRUE(cloud.has_ring() && cloud.has_time() && cloud.has_intensity());
    float latest = 0.0f;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const ReferencePoint& r = reference[i];
      expect_bit_equal(cloud.points[i].x, r.x, i, "x");
      expect_bit_equal(cloud.points[i].y, r.y, i, "y");
      expect_bit_equal(cloud.points[i].z, r.z, i, "z");
      expect_bit_equal(cloud.intensity[i], r.intensity, i, "intensity");
      ASSERT_EQ(cloud.ring[i], r.ring) << "point " << i;
      // The bag stores time as float32 seconds; the reference as integer nanoseconds.
      ASSERT_NEAR(cloud.time[i], double(r.time_ns) * 1e-9, 1e-7) << "point " << i;
      latest = std::max(latest, cloud.time[i]);
    }
    EXPECT_GT(latest, 0.08f);  // one rotation at 11.7 Hz
    EXPECT_LT(latest, 0.09f);
  }
}

TEST(Ros1Bags, TruncatedBagKeepsTheMessagesBeforeTheCutAndSaysWhere) {
  CANYON_REQUIRE_DATA(kPcapBag);
  const auto full = open_recording(data(kPcapBag));
  const std::string bytes = test::read_file(data(kPcapBag));
  const fs::path cut = test::temp_dir("ros1_truncated") / "cut.bag";
  test::write_file(cut, bytes.substr(0, bytes.size() * 6 / 10));
  const auto bag = open_recording(cut);
  ASSERT_GE(bag->size(), 2u);
  ASSERT_LT(bag->size(), full->size());
  ASSERT_EQ(bag->warnings().size(), 1u);
  EXPECT_NE(bag->warnings()[0].find("cut.bag"), std::string::npos) << bag->warnings()[0];
  EXPECT_NE(bag->warnings()[0].find("ends inside the record at byte"), std::string::npos) << bag->warnings()[0];
  for (std::size_t f = 0; f < bag->size(); ++f) {
    EXPECT_EQ(bag->stamps()[f], full->stamps()[f]);
    test::expect_same_cloud(full->read(f), bag->read(f));
  }
}

TEST(Ros1Bags, ACorruptChunkFailsItsMessageAloneNamingIt) {
  CANYON_REQUIRE_DATA(kPcapBag);
  std::string bytes = test::read_file(data(kPcapBag));
  for (std::size_t k = 0; k < 64; ++k) bytes[bytes.size() * 45 / 100 + k] ^= 0x5a;  // inside a middle chunk
  const fs::path bad = test::temp_dir("ros1_corrupt") / "corrupt.bag";
  test::write_file(bad, bytes);
  RecordingOptions options;
  options.record_stamps = true;  // the header pass would read the corrupt message on opening
  const auto bag = open_recording(bad, options);
  ASSERT_EQ(bag->size(), 5u);
  std::size_t failed = 0;
  for (std::size_t f = 0; f < bag->size(); ++f) {
    try {
      bag->read(f);
    } catch (const InputError& e) {
      ++failed;
      EXPECT_NE(std::string(e.what()).find("corrupt.bag, topic /velodyne_points, message " + std::to_string(f)),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(failed, 1u);
  EXPECT_INPUT_ERROR([&] { open_recording(bad); }, "corrupt.bag, topic /velodyne_points, message");
}

TEST(Ros1Bags, RecordTimesReplaceHeaderStampsWhenAsked) {
  CANYON_REQUIRE_DATA(kPairBag);
  RecordingOptions options;
  options.record_stamps = true;
  const auto bag = open_recording(data(kPairBag), options);
  ASSERT_EQ(bag->size(), 2u);
  EXPECT_NEAR(bag->stamps()[1] - bag->stamps()[0], 0.1, 1e-6);
}

TEST(Ros1Bags, SummaryListsTopicFieldsAndCompression) {
  CANYON_REQUIRE_DATA(kPcapBag);
  const RecordingSummary s = inspect_recording(data(kPcapBag));
  EXPECT_EQ(s.format, "ROS 1 bag (lz4 chunks)");
  ASSERT_EQ(s.topics.size(), 1u);
  EXPECT_EQ(s.topics[0].name, "/velodyne_points");
  EXPECT_EQ(s.topics[0].type, "sensor_msgs/PointCloud2");
  EXPECT_EQ(s.topics[0].messages, 5u);
  EXPECT_EQ(s.topics[0].points_first, 43908u);
  EXPECT_EQ(s.topics[0].fields, "x:F4@0 y:F4@4 z:F4@8 intensity:F4@12 ring:U2@16 time:F4@18");
  EXPECT_EQ(inspect_recording(data(kPairBag)).format, "ROS 1 bag (uncompressed chunks)");
}

// Bags written by python3-rosbag, once for the suite.
class WrittenBags : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::temp_dir("ros1_written"));
    const std::string command = std::string(CANYON_DEBIAN_PYTHON) + " " + CANYON_ROS1_FIXTURE_SCRIPT + " " +
                                dir_->string();
    made_ = std::system(command.c_str()) == 0;
  }
  void SetUp() override {
    if (!made_) GTEST_SKIP() << "python3-rosbag (Debian) could not write the fixture bags";
  }
  static fs::path bag(const char* name) { return *dir_ / name; }

  static inline fs::path* dir_ = nullptr;
  static inline bool made_ = false;
};

const Vec3f kPoints[] = {{1.0f, 2.0f, 3.0f},   {4.5f, -1.25f, 0.5f},  {-3.0f, 0.75f, 2.25f},
                         {10.0f, 10.0f, -1.0f}, {0.125f, -7.5f, 1.5f}, {2.0f, 2.5f, -0.5f}};

void expect_points(const PointCloud& cloud, const std::vector<std::size_t>& which) {
  ASSERT_EQ(cloud.size(), which.size());
  for (std::size_t i = 0; i < which.size(); ++i) {
    EXPECT_EQ(cloud.points[i].x, kPoints[which[i]].x) << "point " << i;
    EXPECT_EQ(cloud.points[i].y, kPoints[which[i]].y) << "point " << i;
    EXPECT_EQ(cloud.points[i].z, kPoints[which[i]].z) << "point " << i;
  }
}

TEST_F(WrittenBags, OrganisedCloudWithPaddedRowsInBz2Chunks) {
  EXPECT_EQ(inspect_recording(bag("organised_padded.bag")).format, "ROS 1 bag (bz2 chunks)");
  const auto rec = open_recording(bag("organised_padded.bag"));
  ASSERT_EQ(rec->size(), 1u);
  EXPECT_EQ(rec->stamps()[0], 1700000000.25);
  const PointCloud cloud = rec->read(0);
  expect_points(cloud, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(cloud.intensity, (std::vector<float>{0, 10, 20, 30, 40, 50}));
}

TEST_F(WrittenBags, BigEndianWithIntegerNanosecondTimes) {
  const PointCloud cloud = open_recording(bag("big_endian.bag"))->read(0);
  expect_points(cloud, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(cloud.ring, (std::vector<uint16_t>{0, 1, 2, 3, 4, 5}));
  for (std::size_t k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(cloud.time[k], 1e-6f * float(k));
}

TEST_F(WrittenBags, Float64PositionsAndAbsoluteTimesRelativeToTheStamp) {
  ScanReadReport report;
  const PointCloud cloud = open_recording(bag("float64_xyz.bag"))->read(0, &report);
  expect_points(cloud, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(cloud.intensity, (std::vector<float>{0, 40, 80, 120, 160, 200}));
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_EQ(report.absolute_time_origin, 1700000000.25);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(cloud.time[k], 0.01 * double(k), 1e-6);
}

TEST_F(WrittenBags, NotDenseDropsNaNPointsAndReadsChannelAsRing) {
  ScanReadReport report;
  const PointCloud cloud = open_recording(bag("not_dense.bag"))->read(0, &report);
  expect_points(cloud, {0, 2, 4});
  EXPECT_EQ(report.dropped_nonfinite, 3u);
  EXPECT_EQ(cloud.ring, (std::vector<uint16_t>{0, 2, 4}));
  EXPECT_EQ(cloud.time, (std::vector<float>{0.0f, 1e-6f, 2e-6f}));
}

TEST_F(WrittenBags, SeveralPointCloudTopicsNeedAChoice) {
  EXPECT_INPUT_ERROR([] { open_recording(bag("two_topics.bag")); }, "two_topics.bag",
                     "several PointCloud2 topics", "/front", "/rear", "--topic");
  RecordingOptions options;
  options.topic = "/rear";
  const auto rear = open_recording(bag("two_topics.bag"), options);
  ASSERT_EQ(rear->size(), 1u);
  expect_points(rear->read(0), {0, 1, 2, 3, 4, 5});
  options.topic = "/chatter";
  EXPECT_INPUT_ERROR([&] { open_recording(bag("two_topics.bag"), options); }, "two_topics.bag", "/chatter",
                     "std_msgs/String", "not sensor_msgs/PointCloud2");
  options.topic = "/nope";
  EXPECT_INPUT_ERROR([&] { open_recording(bag("two_topics.bag"), options); }, "no topic /nope", "/front");
  EXPECT_EQ(inspect_recording(bag("two_topics.bag")).topics.size(), 3u);
}

TEST_F(WrittenBags, BadLayoutsNameTheFileTopicAndMessage) {
  EXPECT_INPUT_ERROR([] { open_recording(bag("no_z.bag"))->read(0); }, "no_z.bag", "topic /points",
                     "message 0", "no 'z' field");
  EXPECT_INPUT_ERROR([] { open_recording(bag("past_point_step.bag"))->read(0); }, "past_point_step.bag",
                     "message 0", "field 'intensity'", "runs past point_step 12");
  EXPECT_INPUT_ERROR([] { open_recording(bag("short_data.bag"))->read(0); }, "short_data.bag", "message 0",
                     "row_step 84", "disagrees with the 72 bytes");
}

TEST(Ros1BagErrors, NotABagAndMissingFiles) {
  const fs::path dir = test::temp_dir("ros1_errors");
  test::write_file(dir / "garbage.bag", std::string(5000, 'x'));
  EXPECT_INPUT_ERROR([&] { open_recording(dir / "garbage.bag"); }, "garbage.bag", "rosbag_storage");
  EXPECT_INPUT_ERROR([&] { open_recording(dir / "absent.bag"); }, "absent.bag", "no such file");
  test::write_file(dir / "empty.bag", "");
  EXPECT_INPUT_ERROR([&] { open_recording(dir / "empty.bag"); }, "empty.bag");
}

// A bag record: its header fields ("name=value", each after its uint32 length) and data, each after a uint32 length.
std::string bag_record(const std::vector<std::string>& fields, const std::string& data) {
  std::string header, out;
  for (const std::string& f : fields) {
    test::put<uint32_t>(header, uint32_t(f.size()));
    header += f;
  }
  test::put<uint32_t>(out, uint32_t(header.size()));
  out += header;
  test::put<uint32_t>(out, uint32_t(data.size()));
  return out + data;
}

// Offsets into a bag's bytes: its records (header length, header, data length, data) and their fields.
struct BagBytes {
  const std::string& bytes;
  std::size_t u32(std::size_t at) const {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  }
  bool has_op(std::size_t at, char op) const {
    return bytes.substr(at + 4, u32(at)).find(std::string("op=") + op) != std::string::npos;
  }
  std::size_t data_length_at(std::size_t at) const { return at + 4 + u32(at); }
  std::size_t data_at(std::size_t at) const { return data_length_at(at) + 4; }
  std::size_t next(std::size_t at) const { return data_at(at) + u32(data_length_at(at)); }
  // The first record of `op` from `at` on.
  std::size_t find(std::size_t at, char op) const {
    while (!has_op(at, op)) at = next(at);
    return at;
  }
};

void put_u32(std::string& bytes, std::size_t at, uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); }

// Found by tests/fuzz in CI: a message record inside a chunk whose data length runs past the chunk. The index
// pointed at it, and rosbag_storage copies that many bytes out of its chunk buffer without checking.
TEST(Ros1BagErrors, AMessageRecordPastTheEndOfItsChunkIsNeverGivenToTheLibrary) {
  CANYON_REQUIRE_DATA(kPairBag);
  std::string bytes = test::read_file(data(kPairBag));
  const BagBytes bag_bytes{bytes};
  const std::size_t message = bag_bytes.find(bag_bytes.data_at(bag_bytes.find(13, '\x05')), '\x02');
  const std::size_t length_at = bag_bytes.data_length_at(message);
  put_u32(bytes, length_at, uint32_t(bag_bytes.u32(length_at) + 4096));  // past its chunk, still inside the file
  const fs::path bad = test::temp_dir("ros1_errors") / "long_message.bag";
  test::write_file(bad, bytes);
  const auto bag = open_recording(bad);
  ASSERT_EQ(bag->warnings().size(), 1u);
  EXPECT_NE(bag->warnings()[0].find("points at a record that runs past the end of its chunk"), std::string::npos)
      << bag->warnings()[0];
  ASSERT_EQ(bag->size(), 1u);  // the second chunk's message, read in record order
  EXPECT_GT(bag->read(0).size(), 60000u);
}

// Found by tests/fuzz: a connection record whose data (a header of its own) has a field longer than the data.
// rosbag_storage's header parser copies the field before it checks that it fits.
TEST(Ros1BagErrors, AMalformedConnectionHeaderIsNeverGivenToTheLibrary) {
  CANYON_REQUIRE_DATA(kPairBag);
  std::string bytes = test::read_file(data(kPairBag));
  const BagBytes bag_bytes{bytes};
  const std::size_t connection = bag_bytes.find(13, '\x07');
  const std::size_t first_field = bag_bytes.data_at(connection);
  put_u32(bytes, first_field, uint32_t(bag_bytes.u32(bag_bytes.data_length_at(connection)) + 100));
  const fs::path bad = test::temp_dir("ros1_errors") / "long_field.bag";
  test::write_file(bad, bytes);
  // The record reader finds the first chunk's own copy of the connection, well formed.
  const auto bag = open_recording(bad);
  ASSERT_EQ(bag->warnings().size(), 1u);
  EXPECT_NE(bag->warnings()[0].find("has a malformed connection header"), std::string::npos) << bag->warnings()[0];
  EXPECT_EQ(bag->size(), 2u);
}

// Found by tests/fuzz in a CI rehearsal: an index entry whose time (sec, nsec) overflows when ros::Time
// normalises it; rosbag_storage throws std::runtime_error, not its BagException, from inside Bag::open. The
// bag is read in record order instead, with a warning that names the file and the library's reason.
TEST(Ros1BagErrors, AnIndexTimeOutOfRangeFallsBackToTheRecords) {
  CANYON_REQUIRE_DATA(kPairBag);
  std::string bytes = test::read_file(data(kPairBag));
  const BagBytes bag_bytes{bytes};
  const std::size_t index = bag_bytes.find(13, '\x04');
  const std::size_t entry = bag_bytes.data_at(index);  // the first entry: sec, nsec, offset
  put_u32(bytes, entry, 0xFFFFFFFFu);
  put_u32(bytes, entry + 4, 0xFFFFFFFFu);
  const fs::path bad = test::temp_dir("ros1_errors") / "index_time.bag";
  test::write_file(bad, bytes);
  const auto bag = open_recording(bad);
  ASSERT_EQ(bag->warnings().size(), 1u);
  EXPECT_NE(bag->warnings()[0].find("index_time.bag"), std::string::npos) << bag->warnings()[0];
  EXPECT_NE(bag->warnings()[0].find("no usable index"), std::string::npos) << bag->warnings()[0];
  EXPECT_NE(bag->warnings()[0].find("out of dual 32-bit range"), std::string::npos) << bag->warnings()[0];
  EXPECT_EQ(bag->size(), 2u);
  EXPECT_GT(bag->read(1).size(), 60000u);
}

// Found by tests/fuzz: lengths and sizes that the file cannot hold were allocated for (up to 4 GiB) by rosbag_storage
// and by canyon's record reader, before either found the file too short. Neither is given such a bag now.
TEST(Ros1BagErrors, LengthsPastTheEndOfTheFileAreRefusedBeforeAllocating) {
  const fs::path dir = test::temp_dir("ros1_errors");
  std::string bytes = "#ROSBAG V2.0\n";
  test::put<uint32_t>(bytes, 0xFFFFFFF0u);
  test::write_file(dir / "huge_header.bag", bytes + "op=\x03");
  EXPECT_INPUT_ERROR([&] { open_recording(dir / "huge_header.bag"); }, "huge_header.bag",
                     "rosbag_storage cannot be given", "the record at byte 13 runs past the end of the file");

  const std::string size = std::string("size=") + std::string("\xff\xff\xff\x7f", 4);
  test::write_file(dir / "huge_chunk.bag", "#ROSBAG V2.0\n" + bag_record({"op=\x05", "compression=none", size}, "abcd"));
  EXPECT_INPUT_ERROR([&] { open_recording(dir / "huge_chunk.bag"); }, "huge_chunk.bag",
                     "claims a chunk of 2147483647 bytes");
  EXPECT_INPUT_ERROR([&] { inspect_recording(dir / "huge_chunk.bag"); }, "huge_chunk.bag", "claims a chunk");

  // rosbag_storage reads past a longer first line as if it ended there.
  test::write_file(dir / "long_first_line.bag", "#ROSBAG V2.0    \n" + bag_record({"op=\x03"}, ""));
  EXPECT_INPUT_ERROR([&] { open_recording(dir / "long_first_line.bag"); }, "long_first_line.bag",
                     "first line is not '#ROSBAG V2.0'");
}

}  // namespace
}  // namespace canyon
