// rosbag2 bags as Recordings: a bag directory (metadata.yaml naming its files) or a lone .db3 file. sqlite3
// files are opened read-only (nothing is written beside them) and messages are read through SQLite's blob
// I/O, one at a time. A directory whose storage is MCAP goes to the MCAP reader.
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <memory>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/topic_choice.hpp"
#include "core/io/recordings/recording_formats.hpp"
#include "core/io/recordings/ros2_bag.hpp"

namespace canyon::io_detail {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Metadata {
  std::string storage;  // "sqlite3" or "mcap"
  std::vector<fs::path> files;
  std::string message_compression;  // "" or "zstd"
};

Metadata read_metadata(const fs::path& dir) {
  const fs::path yaml = dir / "metadata.yaml";
  Metadata m;
  try {
    const YAML::Node info = YAML::LoadFile(yaml.string())["rosbag2_bagfile_information"];
    if (!info) throw_file_error(yaml, "no rosbag2_bagfile_information: not a rosbag2 bag's metadata");
    m.storage = info["storage_identifier"].as<std::string>("");
    for (const auto& f : info["relative_file_paths"]) m.files.push_back(f.as<std::string>());
    const std::string format = lowercase(info["compression_format"].as<std::string>(""));
    const std::string mode = lowercase(info["compression_mode"].as<std::string>(""));
    if (mode == "file") {
      throw_file_error(dir, "compressed file by file (compression_mode FILE, " + format +
                                "): canyon reads bags compressed per message; decompress it first (ros2 bag convert)");
    }
    if (mode == "message" && format != "zstd") {
      throw_file_error(yaml, "messages compressed with '" + format + "': canyon reads zstd");
    }
    if (mode == "message") m.message_compression = format;
  } catch (const YAML::Exception& e) {
    throw_file_error(yaml, std::string("not readable YAML: ") + e.what());
  }
  if (m.files.empty()) throw_file_error(yaml, "relative_file_paths names no file");
  for (fs::path& f : m.files) {
    // Older rosbag2 versions wrote paths with the bag directory in front.
    if (!fs::exists(dir / f) && fs::exists(dir / f.filename())) f = f.filename();
    f = dir / f;
    if (!fs::exists(f)) throw_file_error(f, "missing, though " + yaml.string() + " names it");
  }
  if (m.storage.empty()) m.storage = m.files[0].extension() == ".mcap" ? "mcap" : "sqlite3";
  if (m.storage != "sqlite3" && m.storage != "mcap") {
    throw_file_error(yaml, "storage '" + m.storage + "': canyon reads rosbag2 bags stored as sqlite3 or mcap");
  }
  return m;
}

// sqlite3's URI form of the path, read-only. Immutable (no locks, no journal looked for) unless a write-ahead
// log lies beside it: a bag recorded in WAL mode and never closed keeps its last messages there.
std::string read_only_uri(const fs::path& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const unsigned char c : path.string()) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += {'%', hex[c >> 4], hex[c & 15]};
    }
  }
  std::error_code ec;
  return uri + (fs::exists(path.string() + "-wal", ec) ? "?mode=ro" : "?immutable=1");
}

struct DbTopic {
  int64_t id = 0;
  std::string name, type, format;
  uint64_t count = 0;
  int64_t first = 0, last = 0, first_row = 0;  // receive times (ns), the earliest message's row id
};

// One .db3 file of a bag.
class Db3 {
 public:
  explicit Db3(const fs::path& path) : path_(path) {
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(read_only_uri(path).c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
    db_.reset(db);  // sqlite3 hands out a handle even when opening fails
    if (rc != SQLITE_OK) fail(path_, "cannot open");
    Statement topics(*this, "SELECT id, name, type, serialization_format FROM topics ORDER BY id");
    while (topics.step()) topics_.push_back({topics.integer(0), topics.text(1), topics.text(2), topics.text(3)});
    Statement counts(*this,
                     "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages GROUP BY topic_id");
    while (counts.step()) {
      for (DbTopic& t : topics_) {
        if (t.id != counts.integer(0)) continue;
        t.count = static_cast<uint64_t>(counts.integer(1));
        t.first = counts.integer(2);
        t.last = counts.integer(3);
        Statement first(*this, "SELECT id FROM messages WHERE topic_id = ? ORDER BY timestamp, id LIMIT 1", t.id);
        if (first.step()) t.first_row = first.integer(0);
      }
    }
  }
  const fs::path& path() const { return path_; }
  const std::vector<DbTopic>& topics() const { return topics_; }

  // (row id, receive time) of every message of the topic, in receive order.
  std::vector<std::pair<int64_t, int64_t>> messages(int64_t topic_id) const {
    std::vector<std::pair<int64_t, int64_t>> out;
    Statement rows(*this, "SELECT id, timestamp FROM messages WHERE topic_id = ? ORDER BY timestamp, id", topic_id);
    while (rows.step()) out.emplace_back(rows.integer(0), rows.integer(1));
    return out;
  }

  // The data of message `row` (its first `prefix` bytes when not 0) into out.
  void read(int64_t row, std::size_t prefix, const std::string& where, std::string& out) const {
    sqlite3_blob* blob = nullptr;
    if (sqlite3_blob_open(db_.get(), "main", "messages", "data", row, 0, &blob) != SQLITE_OK) {
      sqlite3_blob_close(blob);
      fail(where, "cannot read the message's data");
    }
    const auto size = static_cast<std::size_t>(sqlite3_blob_bytes(blob));
    out.resize(prefix != 0 ? std::min(prefix, size) : size);
    const int rc = sqlite3_blob_read(blob, out.data(), static_cast<int>(out.size()), 0);
    sqlite3_blob_close(blob);
    if (rc != SQLITE_OK) fail(where, "cannot read the message's data");
  }

 private:
  class Statement {
   public:
    Statement(const Db3& db, const char* sql, int64_t parameter = 0) : db_(db) {
      if (sqlite3_prepare_v2(db.db_.get(), sql, -1, &stmt_, nullptr) != SQLITE_OK) db.fail_query();
      if (sqlite3_bind_parameter_count(stmt_) != 0) sqlite3_bind_int64(stmt_, 1, parameter);
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    bool step() {
      const int rc = sqlite3_step(stmt_);
      if (rc != SQLITE_ROW && rc != SQLITE_DONE) db_.fail_query();
      return rc == SQLITE_ROW;
    }
    int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
    std::string text(int col) const {
      const auto* s = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
      return s == nullptr ? "" : s;
    }

   private:
    const Db3& db_;
    sqlite3_stmt* stmt_ = nullptr;
  };

  [[noreturn]] void fail(const fs::path& where, const std::string& what) const {
    throw_file_error(where, what + " (sqlite3: " + sqlite3_errmsg(db_.get()) + ")");
  }
  [[noreturn]] void fail_query() const {
    if (sqlite3_errcode(db_.get()) == SQLITE_NOTADB) fail(path_, "not an sqlite3 database");
    fail(path_, "not a rosbag2 sqlite3 bag, or a damaged one");
  }

  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close(db); }
  };
  fs::path path_;
  std::unique_ptr<sqlite3, Close> db_;
  std::vector<DbTopic> topics_;
};

constexpr std::string_view kZstdMagic{"\x28\xb5\x2f\xfd", 4};

// The .db3 files of a bag, read as one.
struct Db3Bag {
  fs::path path;
  std::vector<std::unique_ptr<Db3>> files;
  std::string compression;  // rosbag2's per-message compression
  bool sniff = false;       // a lone .db3 does not say whether its messages are compressed: zstd frames are

  Db3Bag(const fs::path& bag, const std::vector<fs::path>& dbs, std::string message_compression, bool lone)
      : path(bag), compression(std::move(message_compression)), sniff(lone) {
    for (const auto& f : dbs) files.push_back(std::make_unique<Db3>(f));
  }

  std::string_view payload(uint32_t file, int64_t row, const std::string& where, std::string& blob,
                           std::string& inflated, bool prefix = false) const {
    files[file]->read(row, prefix && compression.empty() ? kCdrStampBytes : 0, where, blob);
    const bool sniffed = sniff && blob.compare(0, kZstdMagic.size(), kZstdMagic) == 0;
    if (compression.empty() && !sniffed) return blob;
    if (sniffed && prefix) files[file]->read(row, 0, where, blob);  // the prefix only told it is a zstd frame
    const std::string problem = decompress("zstd", blob, 0, false, inflated);
    if (!problem.empty()) throw_file_error(where, problem);
    return inflated;
  }

  // Topics merged by name across the files: (name, [(file, topic)]).
  std::vector<std::pair<std::string, std::vector<std::pair<uint32_t, const DbTopic*>>>> topics() const {
    std::vector<std::pair<std::string, std::vector<std::pair<uint32_t, const DbTopic*>>>> out;
    for (uint32_t f = 0; f < files.size(); ++f) {
      for (const DbTopic& t : files[f]->topics()) {
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& o) { return o.first == t.name; });
        if (it == out.end()) it = out.insert(out.end(), {t.name, {}});
        it->second.emplace_back(f, &t);
      }
    }
    return out;
  }
};

RecordingSummary summarize(const Db3Bag& bag) {
  RecordingSummary s;
  s.format = std::string("rosbag2 sqlite3") + (bag.compression.empty() ? "" : " (zstd messages)");
  for (const auto& f : bag.files) s.bytes += fs::file_size(f->path());
  std::string blob, inflated;
  for (const auto& [name, parts] : bag.topics()) {
    TopicSummary t;
    t.name = name;
    t.type = parts.front().second->type;
    std::pair<uint32_t, const DbTopic*> first{0, nullptr};
    for (const auto& [file, topic] : parts) {
      if (topic->count == 0) continue;
      if (first.second == nullptr || topic->first < first.second->first) first = {file, topic};
      t.last_stamp = std::max(t.last_stamp, ns_to_seconds(uint64_t(topic->last)));
      t.messages += topic->count;
    }
    if (first.second != nullptr) t.first_stamp = ns_to_seconds(uint64_t(first.second->first));
    if (first.second != nullptr && is_pointcloud2_type(t.type) && first.second->format == "cdr") {
      const std::string where = message_name(bag.path, name, 0);
      describe_first_message([&] { return bag.payload(first.first, first.second->first_row, where, blob, inflated); },
                             where, t, s.notes);
    }
    s.topics.push_back(t);
  }
  if (bag.files.size() > 1) s.notes.push_back(std::to_string(bag.files.size()) + " .db3 files");
  return s;
}

class SqliteRecording final : public Recording {
 public:
  SqliteRecording(const fs::path& path, const std::vector<fs::path>& files, const RecordingOptions& options,
                  const std::string& compression)
      : Recording(path), bag_(path, files, compression, !fs::is_directory(path)) {
    std::vector<BagTopic> listed;
    const auto topics = bag_.topics();
    for (const auto& [name, parts] : topics) {
      listed.push_back({name, parts.front().second->type, 0});
      for (const auto& part : parts) listed.back().messages += part.second->count;
    }
    topic_ = choose_topic(path_, listed, options.topic);
    for (const auto& [name, parts] : topics) {
      if (name != topic_) continue;
      for (const auto& [file, topic] : parts) {
        if (!is_pointcloud2_type(topic->type) || topic->format != "cdr") {
          throw_file_error(bag_.files[file]->path(), "topic " + topic_ + " holds " + topic->type + " in '" +
                                                         topic->format +
                                                         "': canyon reads sensor_msgs/msg/PointCloud2 in cdr");
        }
        for (const auto& [row, stamp] : bag_.files[file]->messages(topic->id)) rows_.push_back({file, row, stamp});
      }
    }
    std::stable_sort(rows_.begin(), rows_.end(), [](const Row& a, const Row& b) { return a.timestamp < b.timestamp; });
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const std::string where = frame_name(i);
      const Row& r = rows_[i];
      append_stamp(stamps_,
                   options.record_stamps
                       ? ns_to_seconds(uint64_t(r.timestamp))
                       : cdr_header_stamp(bag_.payload(r.file, r.id, where, blob_, inflated_, true), where),
                   where);
      if (options.on_index) options.on_index(i + 1, rows_.size());
    }
  }

  std::string frame_name(std::size_t i) const override {
    return message_name(path_, topic_, i);
  }
  RecordingSummary summary() const override { return summarize(bag_); }

 protected:
  PointCloud read_frame(std::size_t i, ScanReadReport& report) const override {
    const std::string where = frame_name(i);
    const std::string_view cdr = bag_.payload(rows_[i].file, rows_[i].id, where, blob_, inflated_);
    return decode_pointcloud2(parse_cdr_pointcloud2(cdr, where), where, report);
  }

 private:
  struct Row {
    uint32_t file;
    int64_t id, timestamp;
  };
  Db3Bag bag_;
  std::string topic_;
  std::vector<Row> rows_;
  mutable std::string blob_, inflated_;
};

}  // namespace

bool is_rosbag2_directory(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && fs::exists(path / "metadata.yaml", ec);
}

std::unique_ptr<Recording> open_rosbag2(const fs::path& path, const RecordingOptions& options) {
  if (!fs::is_directory(path)) return std::make_unique<SqliteRecording>(path, std::vector<fs::path>{path}, options, "");
  const Metadata m = read_metadata(path);
  if (m.storage == "mcap") return open_mcap_files(path, m.files, options, m.message_compression);
  return std::make_unique<SqliteRecording>(path, m.files, options, m.message_compression);
}

RecordingSummary inspect_rosbag2(const fs::path& path) {
  if (!fs::is_directory(path)) return summarize(Db3Bag(path, {path}, "", true));
  const Metadata m = read_metadata(path);
  if (m.storage == "mcap") return inspect_mcap_files(path, m.files, m.message_compression);
  return summarize(Db3Bag(path, m.files, m.message_compression, false));
}

}  // namespace canyon::io_detail
