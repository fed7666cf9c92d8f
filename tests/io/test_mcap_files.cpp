// MCAP files written byte by byte at test time: every chunk layout canyon reads, and every way a file goes bad.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/recording.hpp"
#include "core/types/error.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/io/ros2_bag_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;
using test::McapLayout;
using test::McapMessage;
using test::McapTopic;

constexpr uint64_t kStart = 1700000000000000000ull;  // ns
constexpr uint64_t kPeriod = 100000000;              // 10 Hz
constexpr uint64_t kLatency = 5000000;               // header stamp 5 ms before the log time

uint32_t points_of(std::size_t i) { return static_cast<uint32_t>(10 + i); }
double header_stamp(std::size_t i) { return 1700000000.0 + (double(i * kPeriod) - double(kLatency)) * 1e-9; }

// Message i of a channel: points_of(i) points, stamped kLatency before its log time.
McapMessage cloud_message(std::size_t i, uint16_t channel = 1, bool big_endian = false) {
  const uint64_t log = kStart + i * kPeriod, stamp = log - kLatency;
  const std::string cdr = test::encode_cdr(
      test::velodyne_cloud(points_of(i), int32_t(stamp / 1000000000), uint32_t(stamp % 1000000000)), big_endian);
  return {channel, log, cdr};
}

std::vector<McapMessage> cloud_messages(std::size_t n) {
  std::vector<McapMessage> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(cloud_message(i));
  return out;
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = test::temp_dir("mcap") / name;
  test::write_file(p, bytes);
  return p;
}

fs::path write_mcap(const std::vector<McapMessage>& messages, const McapLayout& layout = {},
                    const std::vector<McapTopic>& topics = {McapTopic{}}) {
  return write("bag.mcap", test::write_mcap(topics, messages, layout).bytes);
}

void expect_the_messages(const Recording& r, std::size_t n) {
  ASSERT_EQ(r.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(r.stamps()[i], header_stamp(i), 1e-6);
    test::expect_velodyne_cloud(r.read(i), points_of(i));
  }
}

TEST(McapFiles, EveryChunkLayoutReadsTheSame) {
  const struct {
    McapLayout layout;
    const char* format;
    bool linear;  // indexed by a walk through the data section
  } cases[] = {
      {{"", true, 2, true}, "MCAP (uncompressed chunks)", false},
      {{"", true, 2, false}, "MCAP (uncompressed chunks)", true},
      {{"lz4", true, 1, true}, "MCAP (lz4 chunks)", false},
      {{"lz4", true, 3, false}, "MCAP (lz4 chunks)", true},
      {{"zstd", true, 2, true}, "MCAP (zstd chunks)", false},
      {{"", false, 1, true}, "MCAP (no chunks)", true},  // a summary without chunk indexes
      {{"", false, 1, false}, "MCAP (no chunks)", true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.format) + (c.layout.summary ? ", summary" : ", no summary"));
    const fs::path file = write_mcap(cloud_messages(5), c.layout);
    const auto r = open_recording(file);
    expect_the_messages(*r, 5);
    EXPECT_TRUE(r->warnings().empty());
    const RecordingSummary s = r->summary();
    EXPECT_EQ(s.format, c.format);
    EXPECT_EQ(s.bytes, fs::file_size(file));
    ASSERT_EQ(s.topics.size(), 1u);
    EXPECT_EQ(s.topics[0].messages, 5u);
    EXPECT_EQ(s.topics[0].fields, "x:F4@0 y:F4@4 z:F4@8 intensity:F4@12 ring:U2@16 time:F4@18");
    EXPECT_EQ(s.topics[0].points_first, points_of(0));
    EXPECT_NEAR(s.topics[0].first_stamp, 1700000000.0, 1e-6);  // log times
    EXPECT_NEAR(s.topics[0].last_stamp, 1700000000.4, 1e-6);
    EXPECT_EQ(s.notes.size(), c.linear ? 1u : 0u);
    if (c.linear) {
      EXPECT_NE(s.notes[0].find("indexed by reading the whole file"), std::string::npos) << s.notes[0];
    }
  }
}

TEST(McapFiles, RecordStampsAreTheLogTimes) {
  RecordingOptions options;
  options.record_stamps = true;
  const auto r = open_recording(write_mcap(cloud_messages(3)), options);
  ASSERT_EQ(r->size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(r->stamps()[i], 1700000000.0 + double(i) * 0.1, 1e-6);
}

TEST(McapFiles, BigEndianCdrDecodesAsLittleEndian) {
  const auto r = open_recording(write_mcap({cloud_message(0, 1, true), cloud_message(1, 1, true)}));
  expect_the_messages(*r, 2);
}

TEST(McapFiles, HeaderStampsRunningBackwardsAreRefused) {
  std::vector<McapMessage> m = cloud_messages(3);
  std::swap(m[1].data, m[2].data);
  const fs::path file = write_mcap(m);
  EXPECT_INPUT_ERROR([&] { open_recording(file); }, "bag.mcap, topic /points, message 2", "--record-stamps");
  RecordingOptions options;
  options.record_stamps = true;
  EXPECT_EQ(open_recording(file, options)->size(), 3u);
}

TEST(McapFiles, ACutFileKeepsEveryCompleteMessageAndSaysWhere) {
  const test::McapBytes one_per_chunk = test::write_mcap({McapTopic{}}, cloud_messages(4), {"", true, 1, true});
  const test::McapBytes two_per_chunk = test::write_mcap({McapTopic{}}, cloud_messages(4), {"", true, 2, true});
  const struct {
    std::string bytes;
    std::size_t kept;
  } cases[] = {
      {one_per_chunk.bytes.substr(0, one_per_chunk.chunk_offsets[2] + 30), 2},   // in a chunk's header
      {one_per_chunk.bytes.substr(0, one_per_chunk.chunk_offsets[3] - 5), 3},    // in a message index
      {two_per_chunk.bytes.substr(0, two_per_chunk.chunk_offsets[1] + 200), 2},  // in a chunk's 1st message
      {two_per_chunk.bytes.substr(0, two_per_chunk.chunk_offsets[1] + 800), 3},  // in its 2nd message
      {two_per_chunk.bytes.substr(0, two_per_chunk.bytes.size() - 40), 4},       // in the summary
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("cut at byte " + std::to_string(c.bytes.size()));
    const auto r = open_recording(write("cut.mcap", c.bytes));
    expect_the_messages(*r, c.kept);
    ASSERT_EQ(r->warnings().size(), c.kept == 4 ? 0u : 1u);  // the data whole, only the summary lost: no warning
    if (c.kept == 4) continue;
    EXPECT_NE(r->warnings()[0].find("cut.mcap: cut off at byte " + std::to_string(c.bytes.size())), std::string::npos)
        << r->warnings()[0];
  }
  // A compressed chunk cut short: what its complete blocks hold, never a crash.
  const std::string lz4 = test::write_mcap({McapTopic{}}, cloud_messages(4), {"lz4", true, 2, true}).bytes;
  const auto r = open_recording(write("cut_lz4.mcap", lz4.substr(0, lz4.size() / 2)));
  EXPECT_GE(r->size(), 1u);
  EXPECT_LT(r->size(), 4u);
  EXPECT_EQ(r->warnings().size(), 1u);
}

TEST(McapFiles, ACorruptChunkIsAnErrorNamingTheMessage) {
  for (const std::string compression : {"", "zstd", "lz4"}) {
    SCOPED_TRACE("compression '" + compression + "'");
    test::McapBytes f = test::write_mcap({McapTopic{}}, cloud_messages(3), {compression, true, 1, true});
    f.bytes[f.chunk_offsets[1] + 120] ^= 0x10;  // inside the second chunk's records
    const fs::path file = write("corrupt.mcap", f.bytes);
    RecordingOptions options;
    options.record_stamps = true;  // nothing of the chunks is read until read(1)
    const auto r = open_recording(file, options);
    EXPECT_NO_THROW(r->read(0));
    EXPECT_INPUT_ERROR([&] { r->read(1); }, "corrupt.mcap, topic /points, message 1",
                       "chunk at byte " + std::to_string(f.chunk_offsets[1]));
    if (compression.empty()) EXPECT_INPUT_ERROR([&] { r->read(1); }, "CRC mismatch");
    // Without a summary the walk through the data finds it on opening.
    test::McapBytes linear = test::write_mcap({McapTopic{}}, cloud_messages(3), {compression, true, 1, false});
    linear.bytes[linear.chunk_offsets[1] + 120] ^= 0x10;
    const fs::path linear_file = write("corrupt_linear.mcap", linear.bytes);
    EXPECT_INPUT_ERROR([&] { open_recording(linear_file); }, "corrupt_linear.mcap",
                       "chunk at byte " + std::to_string(linear.chunk_offsets[1]));
  }
}

// Sizes a chunk's header states, overwritten in place: the uncompressed size at byte 25 of the record, the stored
// size after the compression name.
void state_chunk_sizes(test::McapBytes& f, std::size_t chunk, uint64_t uncompressed, uint64_t stored) {
  const std::size_t at = f.chunk_offsets[chunk];
  uint32_t name = 0;
  std::memcpy(&name, f.bytes.data() + at + 37, 4);
  std::memcpy(f.bytes.data() + at + 25, &uncompressed, 8);
  std::memcpy(f.bytes.data() + at + 41 + name, &stored, 8);
}

TEST(McapFiles, ImpossibleChunkSizesAreRefusedBeforeAllocating) {
  for (const bool summary : {true, false}) {
    SCOPED_TRACE(summary ? "with a summary" : "without a summary");
    test::McapBytes f = test::write_mcap({McapTopic{}}, cloud_messages(3), {"zstd", true, 1, summary});
    uint64_t stored = 0;
    std::memcpy(&stored, f.bytes.data() + f.chunk_offsets[1] + 41 + 4, 8);
    test::McapBytes huge = f;
    state_chunk_sizes(huge, 1, uint64_t{1} << 63, stored);
    const fs::path file = write("huge.mcap", huge.bytes);
    RecordingOptions options;
    options.record_stamps = true;
    auto open_and_read = [&] { open_recording(file, options)->read(1); };
    EXPECT_INPUT_ERROR(open_and_read, "huge.mcap", "chunk at byte " + std::to_string(f.chunk_offsets[1]),
                       "states 9223372036854775808 bytes decompressed from " + std::to_string(stored));
    // A stored size past the end makes the chunk look cut: its stated size is capped by the bytes present, and
    // 1024 times a stored size this large no longer wraps around to let 2^56 bytes through (a fuzzer's find).
    test::McapBytes cut = f;
    state_chunk_sizes(cut, 1, (uint64_t{1} << 56) - 1, uint64_t{1} << 62);
    const fs::path cut_file = write("cut_sizes.mcap", cut.bytes);
    const std::string chunk = "chunk at byte " + std::to_string(f.chunk_offsets[1]) + " (zstd): corrupt zstd data";
    if (!summary) {  // the walk through the data decodes the chunk on opening
      EXPECT_INPUT_ERROR([&] { open_recording(cut_file, options); }, "cut_sizes.mcap", chunk);
      continue;
    }
    const auto r = open_recording(cut_file, options);
    ASSERT_EQ(r->size(), 3u);
    test::expect_velodyne_cloud(r->read(0), points_of(0));
    test::expect_velodyne_cloud(r->read(2), points_of(2));
    EXPECT_INPUT_ERROR([&] { r->read(1); }, "cut_sizes.mcap, topic /points, message 1", chunk);
  }
}

TEST(McapFiles, AnUnknownCompressionIsNamed) {
  const fs::path file = write_mcap(cloud_messages(2), {"brotli", true, 1, true});
  EXPECT_INPUT_ERROR([&] { open_recording(file); }, "bag.mcap, topic /points, message 0",
                     "unknown compression 'brotli'");
  EXPECT_EQ(inspect_recording(file).format, "MCAP (brotli chunks)");
}

TEST(McapFiles, CdrLengthsPastTheMessageAreAnErrorNamingIt) {
  std::vector<McapMessage> m = cloud_messages(3);
  m[1].data.resize(m[1].data.size() - 10);
  const auto r = open_recording(write_mcap(m));
  EXPECT_NO_THROW(r->read(2));
  EXPECT_INPUT_ERROR([&] { r->read(1); }, "bag.mcap, topic /points, message 1", "data sequence");
}

TEST(McapFiles, TwoPointCloud2TopicsNeedAChoice) {
  const std::vector<McapTopic> topics = {{1, "/points"}, {2, "/points_aux"}, {3, "/imu", "sensor_msgs/msg/Imu"}};
  std::vector<McapMessage> m;
  for (std::size_t i = 0; i < 3; ++i) {
    m.push_back(cloud_message(i, 1));
    if (i < 2) m.push_back(cloud_message(i + 5, 2));
    m.push_back({3, kStart + i * kPeriod, "imu"});
  }
  std::sort(m.begin(), m.end(), [](const auto& a, const auto& b) { return a.log_time < b.log_time; });
  const fs::path file = write_mcap(m, {"zstd", true, 3, true}, topics);
  EXPECT_INPUT_ERROR([&] { open_recording(file); }, "bag.mcap", "several PointCloud2 topics",
                     "/points (sensor_msgs/msg/PointCloud2, 3 messages)",
                     "/points_aux (sensor_msgs/msg/PointCloud2, 2 messages)");
  RecordingOptions options;
  options.topic = "/points_aux";
  const auto aux = open_recording(file, options);
  ASSERT_EQ(aux->size(), 2u);
  test::expect_velodyne_cloud(aux->read(1), points_of(6));
  EXPECT_EQ(aux->frame_name(1), file.string() + ", topic /points_aux, message 1");
  options.topic = "/imu";
  EXPECT_INPUT_ERROR([&] { open_recording(file, options); }, "topic /imu carries sensor_msgs/msg/Imu");
  options.topic = "/nothing";
  EXPECT_INPUT_ERROR([&] { open_recording(file, options); }, "no topic /nothing",
                     "/imu (sensor_msgs/msg/Imu, 3 messages)");
  const RecordingSummary s = inspect_recording(file);
  ASSERT_EQ(s.topics.size(), 3u);
  EXPECT_EQ(s.topics[1].points_first, points_of(5));
  EXPECT_EQ(s.topics[2].type, "sensor_msgs/msg/Imu");
  EXPECT_EQ(s.topics[2].fields, "");
}

TEST(McapFiles, OnlyCdrPointCloud2IsRead) {
  const fs::path file =
      write_mcap(cloud_messages(1), {}, {McapTopic{1, "/points", "sensor_msgs/msg/PointCloud2", "json"}});
  EXPECT_INPUT_ERROR([&] { open_recording(file); }, "bag.mcap", "topic /points", "'json'");
  EXPECT_INPUT_ERROR([&] { open_recording(write("junk.mcap", "not an mcap file at all")); }, "junk.mcap",
                     "not an MCAP file");
}

}  // namespace
}  // namespace canyon
