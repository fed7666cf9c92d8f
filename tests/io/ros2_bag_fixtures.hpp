#pragma once
// ROS 2 bags written byte by byte for the tests, independently of canyon's readers: CDR PointCloud2 messages,
// MCAP files (Debian has no MCAP writer; chunks compressed with liblz4's frame API and libzstd) and rosbag2
// sqlite3 files (made with libsqlite3, in rosbag2's table layout); and the check of what they decode to.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/types/point_cloud.hpp"

namespace canyon::test {

struct Field2 {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;
  uint32_t count = 1;
};

struct Cloud2 {
  int32_t sec = 0;
  uint32_t nsec = 0;
  std::string frame_id = "lidar";
  uint32_t height = 1, width = 0;
  std::vector<Field2> fields;
  bool is_bigendian = false;
  uint32_t point_step = 0, row_step = 0;
  std::string data;
  bool is_dense = true;
};

// n points in the Velodyne driver's layout (x y z intensity F4, ring U2 at 16, time F4 at 18, 22 bytes):
// point k at (k + 1, 2k, -k / 2), intensity k % 100, ring k % 32, time k * 1e-5 s.
Cloud2 velodyne_cloud(uint32_t n, int32_t sec, uint32_t nsec);
// The cloud velodyne_cloud(n, ...) decodes to, every attribute checked.
void expect_velodyne_cloud(const PointCloud& cloud, uint32_t n);

// The message as plain CDR, little- or big-endian.
std::string encode_cdr(const Cloud2& c, bool big_endian = false);

struct McapTopic {
  uint16_t id = 1;
  std::string topic = "/points", type = "sensor_msgs/msg/PointCloud2", encoding = "cdr";
};
struct McapMessage {
  uint16_t channel = 1;
  uint64_t log_time = 0;  // ns
  std::string data;
};
struct McapLayout {
  std::string compression;  // "", "lz4", "zstd", or any other name (then stored uncompressed under it)
  bool chunked = true;
  std::size_t per_chunk = 1;  // messages per chunk
  bool summary = true;        // schemas, channels, statistics and chunk indexes after the data
};
struct McapBytes {
  std::string bytes;
  std::vector<std::size_t> chunk_offsets;  // of each Chunk record
};

// Schemas and channels go into the first chunk (at the top when unchunked), as rosbag2's writer puts them.
McapBytes write_mcap(const std::vector<McapTopic>& topics, const std::vector<McapMessage>& messages,
                     const McapLayout& layout = {});

struct DbTopic {
  int64_t id = 1;
  std::string name = "/points", type = "sensor_msgs/msg/PointCloud2", format = "cdr";
};
struct DbMessage {
  int64_t topic_id = 1;
  int64_t timestamp = 0;  // ns
  std::string data;
};
// A rosbag2 sqlite3 file (schema version 4 tables); messages inserted in the order given.
void write_db3(const std::filesystem::path& path, const std::vector<DbTopic>& topics,
               const std::vector<DbMessage>& messages);
// As write_db3, in WAL mode with the connection left open, as a recorder still running leaves it: the messages
// stay in the -wal file beside it until the returned handle is dropped.
std::shared_ptr<void> write_db3_still_recording(const std::filesystem::path& path, const std::vector<DbTopic>& topics,
                                                const std::vector<DbMessage>& messages);

// rosbag2's metadata.yaml naming `files`, with the given storage and compression mode ("", "message", "file").
std::string rosbag2_metadata(const std::string& storage, const std::vector<std::string>& files,
                             const std::string& compression_mode = "");

std::string zstd_compress(const std::string& raw);

}  // namespace canyon::test
