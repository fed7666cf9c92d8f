#include "tests/io/ros2_bag_fixtures.hpp"

#include <lz4frame.h>
#include <sqlite3.h>
#include <zlib.h>
#include <zstd.h>

#include <map>
#include <memory>
#include <stdexcept>

#include "tests/io/io_fixtures.hpp"

namespace canyon::test {
namespace {

// CDR: every number aligned to its size, counted from the byte after the 4-byte encapsulation header.
class CdrWriter {
 public:
  explicit CdrWriter(bool big_endian) : big_(big_endian) { out.append(big_endian ? "\0\0\0\0" : "\0\1\0\0", 4); }
  template <typename T>
  void number(T v) {
    while ((out.size() - 4) % sizeof(T) != 0) out += '\0';
    put(out, v, big_);
  }
  void string(const std::string& s) {
    number<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    out += s;
    out += '\0';
  }
  std::string out;

 private:
  bool big_;
};

std::string lp_string(const std::string& s) {
  std::string out;
  put<uint32_t>(out, static_cast<uint32_t>(s.size()));
  return out + s;
}

std::string record(uint8_t opcode, const std::string& content) {
  std::string out(1, static_cast<char>(opcode));
  put<uint64_t>(out, content.size());
  return out + content;
}

std::string schema_record(const McapTopic& t) {
  std::string c;
  put<uint16_t>(c, t.id);
  c += lp_string(t.type) + lp_string("ros2msg") + lp_string("# the .msg text");
  return record(0x03, c);
}

std::string channel_record(const McapTopic& t) {
  std::string c;
  put<uint16_t>(c, t.id);
  put<uint16_t>(c, t.id);  // schema id
  c += lp_string(t.topic) + lp_string(t.encoding);
  put<uint32_t>(c, 0);  // no metadata
  return record(0x04, c);
}

std::string message_record(const McapMessage& m) {
  std::string c;
  put<uint16_t>(c, m.channel);
  put<uint32_t>(c, 0);  // sequence
  put<uint64_t>(c, m.log_time);
  put<uint64_t>(c, m.log_time);
  return record(0x05, c + m.data);
}

std::string compress(const std::string& how, const std::string& raw) {
  if (how == "zstd") return zstd_compress(raw);
  if (how != "lz4") return raw;
  std::string out(LZ4F_compressFrameBound(raw.size(), nullptr), '\0');
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), raw.data(), raw.size(), nullptr);
  if (LZ4F_isError(n)) throw std::runtime_error("LZ4F_compressFrame failed");
  out.resize(n);
  return out;
}

uint32_t crc_of(const std::string& s) {
  return static_cast<uint32_t>(crc32_z(0, reinterpret_cast<const Bytef*>(s.data()), s.size()));
}

}  // namespace

Cloud2 velodyne_cloud(uint32_t n, int32_t sec, uint32_t nsec) {
  Cloud2 c;
  c.sec = sec;
  c.nsec = nsec;
  c.width = n;
  c.fields = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"intensity", 12, 7}, {"ring", 16, 4}, {"time", 18, 7}};
  c.point_step = 22;
  c.row_step = 22 * n;
  for (uint32_t k = 0; k < n; ++k) {
    put<float>(c.data, float(k + 1));
    put<float>(c.data, float(2 * k));
    put<float>(c.data, -0.5f * float(k));
    put<float>(c.data, float(k % 100));
    put<uint16_t>(c.data, static_cast<uint16_t>(k % 32));
    put<float>(c.data, float(k) * 1e-5f);
  }
  return c;
}

void expect_velodyne_cloud(const PointCloud& cloud, uint32_t n) {
  ASSERT_EQ(cloud.size(), n);
  ASSERT_TRUE(cloud.has_intensity() && cloud.has_ring() && cloud.has_time());
  for (uint32_t k = 0; k < n; ++k) {
    ASSERT_EQ(cloud.points[k].x, float(k + 1)) << "point " << k;
    ASSERT_EQ(cloud.points[k].y, float(2 * k)) << "point " << k;
    ASSERT_EQ(cloud.points[k].z, -0.5f * float(k)) << "point " << k;
    ASSERT_EQ(cloud.intensity[k], float(k % 100)) << "point " << k;
    ASSERT_EQ(cloud.ring[k], k % 32) << "point " << k;
    ASSERT_EQ(cloud.time[k], float(k) * 1e-5f) << "point " << k;
  }
}

std::string encode_cdr(const Cloud2& c, bool big_endian) {
  CdrWriter w(big_endian);
  w.number<int32_t>(c.sec);
  w.number<uint32_t>(c.nsec);
  w.string(c.frame_id);
  w.number<uint32_t>(c.height);
  w.number<uint32_t>(c.width);
  w.number<uint32_t>(static_cast<uint32_t>(c.fields.size()));
  for (const Field2& f : c.fields) {
    w.string(f.name);
    w.number<uint32_t>(f.offset);
    w.number<uint8_t>(f.datatype);
    w.number<uint32_t>(f.count);
  }
  w.number<uint8_t>(c.is_bigendian);
  w.number<uint32_t>(c.point_step);
  w.number<uint32_t>(c.row_step);
  w.number<uint32_t>(static_cast<uint32_t>(c.data.size()));
  w.out += c.data;
  w.number<uint8_t>(c.is_dense);
  return w.out;
}

McapBytes write_mcap(const std::vector<McapTopic>& topics, const std::vector<McapMessage>& messages,
                     const McapLayout& layout) {
  McapBytes f;
  std::string& out = f.bytes;
  const std::string magic("\x89MCAP0\r\n", 8);
  out = magic + record(0x01, lp_string("ros2") + lp_string("canyon tests"));
  std::string definitions;
  for (const McapTopic& t : topics) definitions += schema_record(t) + channel_record(t);
  std::string chunk_indexes;
  if (!layout.chunked) {
    out += definitions;
    for (const McapMessage& m : messages) out += message_record(m);
  }
  for (std::size_t b = 0; layout.chunked && b < messages.size(); b += layout.per_chunk) {
    std::string records = b == 0 ? definitions : "";
    std::map<uint16_t, std::string> entries;
    const uint64_t start = messages[b].log_time;
    uint64_t end = start;
    for (std::size_t k = b; k < std::min(messages.size(), b + layout.per_chunk); ++k) {
      put<uint64_t>(entries[messages[k].channel], messages[k].log_time);
      put<uint64_t>(entries[messages[k].channel], records.size());
      records += message_record(messages[k]);
      end = std::max(end, messages[k].log_time);
    }
    const std::string packed = compress(layout.compression, records);
    std::string c;
    put<uint64_t>(c, start);
    put<uint64_t>(c, end);
    put<uint64_t>(c, records.size());
    put<uint32_t>(c, crc_of(records));
    c += lp_string(layout.compression);
    put<uint64_t>(c, packed.size());
    c += packed;
    const std::size_t chunk_at = out.size();
    f.chunk_offsets.push_back(chunk_at);
    out += record(0x06, c);
    const std::size_t chunk_length = out.size() - chunk_at, index_at = out.size();
    std::string offsets;
    for (const auto& [channel, e] : entries) {
      put<uint16_t>(offsets, channel);
      put<uint64_t>(offsets, out.size());
      std::string mi;
      put<uint16_t>(mi, channel);
      put<uint32_t>(mi, static_cast<uint32_t>(e.size()));
      out += record(0x07, mi + e);
    }
    std::string ci;
    put<uint64_t>(ci, start);
    put<uint64_t>(ci, end);
    put<uint64_t>(ci, chunk_at);
    put<uint64_t>(ci, chunk_length);
    put<uint32_t>(ci, static_cast<uint32_t>(offsets.size()));
    ci += offsets;
    put<uint64_t>(ci, out.size() - index_at);
    ci += lp_string(layout.compression);
    put<uint64_t>(ci, packed.size());
    put<uint64_t>(ci, records.size());
    chunk_indexes += record(0x08, ci);
  }
  std::string data_end;
  put<uint32_t>(data_end, 0);
  out += record(0x0f, data_end);
  uint64_t summary_start = 0;
  if (layout.summary) {
    summary_start = out.size();
    out += definitions;
    std::string st;
    put<uint64_t>(st, messages.size());
    put<uint16_t>(st, static_cast<uint16_t>(topics.size()));
    put<uint32_t>(st, static_cast<uint32_t>(topics.size()));
    put<uint32_t>(st, 0);  // attachments
    put<uint32_t>(st, 0);  // metadata
    put<uint32_t>(st, static_cast<uint32_t>(f.chunk_offsets.size()));
    put<uint64_t>(st, messages.empty() ? 0 : messages.front().log_time);
    put<uint64_t>(st, messages.empty() ? 0 : messages.back().log_time);
    put<uint32_t>(st, 0);  // no per-channel counts
    out += record(0x0b, st) + chunk_indexes;
  }
  std::string footer;
  put<uint64_t>(footer, summary_start);
  put<uint64_t>(footer, 0);
  put<uint32_t>(footer, 0);
  out += record(0x02, footer) + magic;
  return f;
}

namespace {

sqlite3* fill_db3(const std::filesystem::path& path, const std::vector<DbTopic>& topics,
                  const std::vector<DbMessage>& messages, bool wal) {
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) throw std::runtime_error("sqlite3_open failed");
  auto exec = [&](const char* sql) {
    if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) throw std::runtime_error(sqlite3_errmsg(db));
  };
  exec(wal ? "PRAGMA journal_mode = WAL; PRAGMA wal_autocheckpoint = 0; BEGIN;"
           : "PRAGMA synchronous = OFF; BEGIN;");  // a test file needs no durability
  exec(
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);"
      "INSERT INTO schema VALUES (4, 'jazzy');"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
      "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,type_description_hash TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL,"
      "data BLOB NOT NULL);"
      "CREATE INDEX timestamp_idx ON messages (timestamp ASC);");
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO topics VALUES (?, ?, ?, ?, '', '')", -1, &st, nullptr);
  for (const DbTopic& t : topics) {
    sqlite3_bind_int64(st, 1, t.id);
    sqlite3_bind_text(st, 2, t.name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 3, t.type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 4, t.format.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(st) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db));
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)", -1, &st, nullptr);
  for (const DbMessage& m : messages) {
    sqlite3_bind_int64(st, 1, m.topic_id);
    sqlite3_bind_int64(st, 2, m.timestamp);
    sqlite3_bind_blob(st, 3, m.data.data(), static_cast<int>(m.data.size()), SQLITE_TRANSIENT);
    if (sqlite3_step(st) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db));
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  exec("COMMIT;");
  return db;
}

}  // namespace

void write_db3(const std::filesystem::path& path, const std::vector<DbTopic>& topics,
               const std::vector<DbMessage>& messages) {
  sqlite3_close(fill_db3(path, topics, messages, false));
}

std::shared_ptr<void> write_db3_still_recording(const std::filesystem::path& path, const std::vector<DbTopic>& topics,
                                                const std::vector<DbMessage>& messages) {
  return std::shared_ptr<void>(fill_db3(path, topics, messages, true), [](void* db) {
    sqlite3_close(static_cast<sqlite3*>(db));
  });
}

std::string rosbag2_metadata(const std::string& storage, const std::vector<std::string>& files,
                             const std::string& compression_mode) {
  std::string y = "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: " + storage + "\n";
  y += "  compression_format: \"" + std::string(compression_mode.empty() ? "" : "zstd") + "\"\n";
  y += "  compression_mode: \"" + compression_mode + "\"\n  relative_file_paths:\n";
  for (const auto& f : files) y += "    - " + f + "\n";
  return y + "  ros_distro: jazzy";
}

std::string zstd_compress(const std::string& raw) {
  std::string out(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error("ZSTD_compress failed");
  out.resize(n);
  return out;
}

}  // namespace canyon::test
