// A ROS 1 bag (format 2.0) read record by record in file order. Only for bags whose index rosbag_storage
// cannot use: rosbag writes the index when it closes the file, so a recording cut off mid-write has none, and
// the C++ library has no reindex. Records: a uint32 header length, header fields "name=value" (each prefixed
// by its uint32 length), a uint32 data length, the data; op 0x05 chunks hold connection (0x07) and message
// (0x02) records, compressed as a whole.
#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/recordings/ros1_messages.hpp"
#include "core/types/error.hpp"

namespace canyon::io_detail {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
enum Op : uint8_t { kMessage = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05, kChunkInfo = 0x06, kConnection = 0x07 };
constexpr std::size_t kIndexEntryBytes = 12;  // an index data record's entry: time (8), offset in the chunk (4)

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

using Fields = std::map<std::string, std::string, std::less<>>;

// The header's fields; false when a field's length runs past the header.
bool parse_fields(std::string_view header, Fields& fields) {
  fields.clear();
  while (!header.empty()) {
    uint32_t n = 0;
    if (header.size() < 4) return false;
    std::memcpy(&n, header.data(), 4);
    header.remove_prefix(4);
    if (n > header.size()) return false;
    const std::string_view field = header.substr(0, n);
    header.remove_prefix(n);
    const std::size_t eq = field.find('=');
    if (eq == std::string_view::npos) return false;
    fields.emplace(std::string(field.substr(0, eq)), std::string(field.substr(eq + 1)));
  }
  return true;
}

template <typename T>
std::optional<T> field_value(const Fields& fields, const char* name) {
  const auto it = fields.find(name);
  if (it == fields.end() || it->second.size() != sizeof(T)) return std::nullopt;
  T v;
  std::memcpy(&v, it->second.data(), sizeof(T));
  return v;
}

std::string field_text(const Fields& fields, const char* name) {
  const auto it = fields.find(name);
  return it == fields.end() ? std::string() : it->second;
}

// One record of a buffer (a decompressed chunk): false when it runs past the end.
bool next_record(std::string_view& rest, std::string_view& header, std::string_view& data) {
  uint32_t n = 0;
  if (rest.size() < 4) return false;
  std::memcpy(&n, rest.data(), 4);
  if (rest.size() - 4 < n) return false;
  header = rest.substr(4, n);
  rest.remove_prefix(4 + std::size_t(n));
  if (rest.size() < 4) return false;
  std::memcpy(&n, rest.data(), 4);
  if (rest.size() - 4 < n) return false;
  data = rest.substr(4, n);
  rest.remove_prefix(4 + std::size_t(n));
  return true;
}

struct MessageEntry {
  uint32_t connection = 0;
  double time = 0.0;
  long chunk_offset = -1;  // file offset of the chunk's data, -1 for a message outside chunks
  std::size_t offset = 0, size = 0;  // of the message data: in the decompressed chunk, or in the file
};

struct ChunkEntry {
  std::string compression;
  std::size_t stored = 0, uncompressed = 0;
};

void read_at(std::FILE* file, long offset, char* out, std::size_t n, const std::string& where) {
  if (std::fseek(file, offset, SEEK_SET) != 0 || std::fread(out, 1, n, file) != n) {
    throw_file_error(where, "cannot read " + std::to_string(n) + " bytes at offset " + std::to_string(offset));
  }
}

enum class Decoded { kWhole, kRefused, kShort };

// A chunk's records from its stored bytes: kRefused when the decompressor fails (rosbag_storage refuses such a chunk
// too), kShort when it gives fewer bytes than the chunk's size field says.
Decoded decode_chunk(std::string stored, const ChunkEntry& chunk, std::string& out) {
  if (chunk.compression == "none") {
    out = std::move(stored);
    return Decoded::kWhole;
  }
  // Left uninitialised: a corrupt size costs address space, not memory, until the decompressor fails.
  const std::unique_ptr<char[]> buffer(new char[chunk.uncompressed]);
  unsigned int size = static_cast<unsigned int>(chunk.uncompressed);
  int rc = 1;
  if (chunk.compression == "bz2") {
    rc = BZ2_bzBuffToBuffDecompress(buffer.get(), &size, stored.data(), static_cast<unsigned int>(stored.size()), 0, 0);
    rc = rc == BZ_OK ? 0 : rc;
  } else if (chunk.compression == "lz4") {
    rc = roslz4_buffToBuffDecompress(stored.data(), static_cast<unsigned int>(stored.size()), buffer.get(), &size);
  }
  if (rc != 0) return Decoded::kRefused;
  if (size != chunk.uncompressed) return Decoded::kShort;
  out.assign(buffer.get(), size);
  return Decoded::kWhole;
}

void load_chunk(std::FILE* file, long offset, const ChunkEntry& chunk, std::string& out, const std::string& where) {
  std::string stored(chunk.stored, '\0');
  read_at(file, offset, stored.data(), stored.size(), where);
  if (chunk.compression != "none" && chunk.compression != "bz2" && chunk.compression != "lz4") {
    throw_file_error(where, "chunk at offset " + std::to_string(offset) + " has unknown compression '" +
                                chunk.compression + "'");
  }
  if (decode_chunk(std::move(stored), chunk, out) != Decoded::kWhole) {
    throw_file_error(where, "corrupt " + chunk.compression + " chunk at offset " + std::to_string(offset));
  }
}

class RecordMessages final : public Ros1Messages {
 public:
  RecordMessages(const std::filesystem::path& path, std::string& warning) : path_(path) {
    file_.reset(std::fopen(path.c_str(), "rb"));
    if (!file_) throw_file_error(path, "cannot open");
    std::string magic(kMagic.size(), '\0');
    if (std::fread(magic.data(), 1, magic.size(), file_.get()) != magic.size() || magic != kMagic) {
      throw_file_error(path, "not a ROS 1 bag (no '#ROSBAG V2.0' line at its start)");
    }
    index_records(warning);
    if (entries_.empty()) throw_file_error(path, "no complete message in the bag" + (warning.empty() ? "" : ": " + warning));
  }

  std::vector<BagTopic> topics() const override {
    std::map<std::string, BagTopic> by_name;
    for (const auto& [id, c] : connections_) by_name[c.name] = {c.name, c.type, 0};
    for (const MessageEntry& e : entries_) ++by_name[connections_.at(e.connection).name].messages;
    std::vector<BagTopic> out;
    for (auto& [name, t] : by_name) out.push_back(t);
    return out;
  }

  void select(const std::string& topic) override {
    selected_.clear();
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      if (connections_.at(entries_[k].connection).name == topic) selected_.push_back(k);
    }
    std::stable_sort(selected_.begin(), selected_.end(),
                     [&](std::size_t a, std::size_t b) { return entries_[a].time < entries_[b].time; });
  }

  std::size_t size() const override { return selected_.size(); }
  double record_time(std::size_t i) const override { return entries_[selected_[i]].time; }

  void read(std::size_t i, std::string& out, const std::string& where) override {
    const MessageEntry& e = entries_[selected_[i]];
    if (e.chunk_offset < 0) {
      out.resize(e.size);
      read_at(file_.get(), long(e.offset), out.data(), e.size, where);
      return;
    }
    if (cached_chunk_ != e.chunk_offset) {
      cached_chunk_ = -1;
      load_chunk(file_.get(), e.chunk_offset, chunks_.at(e.chunk_offset), cache_, where);
      cached_chunk_ = e.chunk_offset;
    }
    out.assign(cache_, e.offset, e.size);
  }

 private:
  struct Connection {
    std::string name, type;
  };

  void add_connection(const Fields& header, std::string_view data) {
    Fields details;
    const auto id = field_value<uint32_t>(header, "conn");
    if (!id || !parse_fields(data, details)) return;
    connections_[*id] = {field_text(header, "topic"), field_text(details, "type")};
  }

  // A message record whose connection is known; `offset` locates its data.
  void add_message(const Fields& header, long chunk_offset, std::size_t offset, std::size_t size) {
    const auto id = field_value<uint32_t>(header, "conn");
    const auto time = field_value<uint64_t>(header, "time");
    if (!id || !time || connections_.count(*id) == 0) return;
    const double t = double(uint32_t(*time)) + double(uint32_t(*time >> 32)) * 1e-9;
    entries_.push_back({*id, t, chunk_offset, offset, size});
  }

  void index_chunk(long data_offset, const ChunkEntry& chunk) {
    std::string bytes;
    load_chunk(file_.get(), data_offset, chunk, bytes, path_.string());
    std::string_view rest = bytes, header, data;
    Fields fields;
    while (next_record(rest, header, data)) {
      if (!parse_fields(header, fields)) break;
      const auto op = field_value<uint8_t>(fields, "op");
      if (op == kConnection) add_connection(fields, data);
      if (op == kMessage) add_message(fields, data_offset, std::size_t(data.data() - bytes.data()), data.size());
    }
    chunks_[data_offset] = chunk;
  }

  // Top-level records in file order; chunks are decompressed once here to find their messages.
  void index_records(std::string& warning) {
    std::string header;
    Fields fields;
    for (;;) {
      const long at = std::ftell(file_.get());
      uint32_t header_size = 0, data_size = 0;
      const std::size_t got = std::fread(&header_size, 1, 4, file_.get());
      if (got == 0) return;  // the end of a complete file
      // A header longer than the rest of the file is a cut-off record, found without allocating for its length.
      const bool fits = got == 4 && long(header_size) <= file_size() - at - 4;
      header.resize(fits ? header_size : 0);
      const bool complete = fits && std::fread(header.data(), 1, header_size, file_.get()) == header_size &&
                            std::fread(&data_size, 1, 4, file_.get()) == 4;
      const long data_offset = std::ftell(file_.get());
      if (!complete || std::fseek(file_.get(), long(data_size), SEEK_CUR) != 0 ||
          data_offset + long(data_size) > file_size()) {
        warning = "the file ends inside the record at byte " + std::to_string(at) + ": kept the " +
                  std::to_string(entries_.size()) + " messages before it";
        return;
      }
      if (!parse_fields(header, fields)) {
        warning = "a malformed record header at byte " + std::to_string(at) + ": kept the messages before it";
        return;
      }
      const auto op = field_value<uint8_t>(fields, "op");
      if (op == kChunk) {
        const auto size = field_value<uint32_t>(fields, "size");
        if (!size) throw_file_error(path_, "chunk at byte " + std::to_string(at) + " has no size");
        if (*size > kMaxChunkBytes) {
          throw_file_error(path_, "chunk at byte " + std::to_string(at) + " claims " + std::to_string(*size) +
                                      " bytes uncompressed, more than the " + std::to_string(kMaxChunkBytes) + " canyon reads");
        }
        index_chunk(data_offset, {field_text(fields, "compression"), data_size, *size});
      } else if (op == kConnection) {
        std::string data(data_size, '\0');
        read_at(file_.get(), data_offset, data.data(), data_size, path_.string());
        add_connection(fields, data);
      } else if (op == kMessage) {
        add_message(fields, -1, std::size_t(data_offset), data_size);
      }
      std::fseek(file_.get(), data_offset + long(data_size), SEEK_SET);
    }
  }

  long file_size() {
    if (size_ < 0) {
      std::error_code ec;
      size_ = long(std::filesystem::file_size(path_, ec));
    }
    return size_;
  }

  std::filesystem::path path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  long size_ = -1;
  std::map<uint32_t, Connection> connections_;
  std::vector<MessageEntry> entries_;
  std::map<long, ChunkEntry> chunks_;
  std::vector<std::size_t> selected_;
  long cached_chunk_ = -1;
  std::string cache_;
};

}  // namespace

std::unique_ptr<Ros1Messages> scan_bag_records(const std::filesystem::path& path, std::string& warning) {
  return std::make_unique<RecordMessages>(path, warning);
}

std::string index_problem(const std::filesystem::path& path, std::size_t& largest_chunk) {
  largest_chunk = 0;
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  std::string magic(kMagic.size(), '\0');
  if (!file || ec) return "";  // the library says why it cannot open it
  if (std::fread(magic.data(), 1, magic.size(), file.get()) != magic.size() || magic != kMagic) {
    return "its first line is not '#ROSBAG V2.0'";
  }
  std::map<uint64_t, uint32_t> chunks;  // uncompressed size by record offset
  std::vector<uint64_t> records, chunk_positions;
  uint64_t index_pos = 0;
  // The chunk the index data records that follow it point into, its file offset, and its records once read.
  ChunkEntry chunk;
  long chunk_at = -1;
  std::string chunk_bytes;
  enum { kUnread, kDecoded, kRefused } chunk_state = kUnread;
  std::string header, data;
  Fields fields, record_fields;
  for (uint64_t at = kMagic.size(); at < file_size;) {
    const std::string where = "the record at byte " + std::to_string(at);
    uint32_t header_size = 0, data_size = 0;
    if (file_size - at < 8 || std::fread(&header_size, 1, 4, file.get()) != 4 || header_size > file_size - at - 8) {
      return where + " runs past the end of the file";
    }
    header.resize(header_size);
    if (std::fread(header.data(), 1, header_size, file.get()) != header_size ||
        std::fread(&data_size, 1, 4, file.get()) != 4 || data_size > file_size - at - 8 - header_size) {
      return where + " runs past the end of the file";
    }
    if (!parse_fields(header, fields)) return where + " has a malformed header";
    records.push_back(at);
    const auto op = field_value<uint8_t>(fields, "op");
    bool skip = true;
    if (op == kBagHeader) index_pos = field_value<uint64_t>(fields, "index_pos").value_or(0);
    if (op == kChunkInfo) chunk_positions.push_back(field_value<uint64_t>(fields, "chunk_pos").value_or(0));
    if (op == kChunk) {
      chunk = {field_text(fields, "compression"), data_size, field_value<uint32_t>(fields, "size").value_or(0)};
      chunk_at = long(at + 8 + header_size);
      chunk_state = kUnread;
      if (chunk.uncompressed > kMaxChunkBytes) return where + " claims a chunk of " + std::to_string(chunk.uncompressed) + " bytes";
      // rosbag_storage keeps an uncompressed chunk's stored bytes and trusts its size field to match them.
      if (chunk.compression == "none" && chunk.stored != chunk.uncompressed) {
        return where + " is an uncompressed chunk of " + std::to_string(chunk.stored) + " bytes whose size field says " +
               std::to_string(chunk.uncompressed);
      }
      chunks[at] = uint32_t(chunk.uncompressed);
      largest_chunk = std::max(largest_chunk, chunk.uncompressed);
    }
    if (op == kIndexData) {  // every entry must point at a whole record of the chunk before it
      data.resize(data_size);
      if (std::fread(data.data(), 1, data_size, file.get()) != data_size) return where + " cannot be read";
      if (data_size % kIndexEntryBytes != 0) return where + " has index entries of a size other than 12 bytes";
      for (std::size_t k = 8; k < data.size(); k += kIndexEntryBytes) {
        uint32_t offset = 0;
        std::memcpy(&offset, data.data() + k, 4);
        if (offset >= chunk.uncompressed) return where + " points past the end of its chunk";
        // rosbag_storage copies a message's bytes out of the chunk by the lengths its record gives, unchecked.
        if (chunk_state == kUnread) {
          const long resume = std::ftell(file.get());
          std::string stored(chunk.stored, '\0');
          if (std::fseek(file.get(), chunk_at, SEEK_SET) != 0 ||
              std::fread(stored.data(), 1, stored.size(), file.get()) != stored.size()) {
            return where + " follows a chunk that cannot be read";
          }
          const Decoded decoded = decode_chunk(std::move(stored), chunk, chunk_bytes);
          if (decoded == Decoded::kShort) return where + " follows a chunk that decompresses to fewer bytes than its size";
          chunk_state = decoded == Decoded::kWhole ? kDecoded : kRefused;
          if (std::fseek(file.get(), resume, SEEK_SET) != 0) return where + " cannot be read";
        }
        if (chunk_state == kRefused) continue;  // each of its messages fails alone when read
        std::string_view rest = std::string_view(chunk_bytes).substr(offset), record_header, record_data;
        if (!next_record(rest, record_header, record_data)) {
          return where + " points at a record that runs past the end of its chunk";
        }
        if (!parse_fields(record_header, record_fields)) return where + " points at a record with a malformed header";
      }
      skip = false;
    }
    // Its data is a header too, and rosbag_storage's header parser reads a field's length before checking it fits.
    if (op == kConnection) {
      data.resize(data_size);
      if (std::fread(data.data(), 1, data_size, file.get()) != data_size) return where + " cannot be read";
      if (!parse_fields(data, record_fields)) return where + " has a malformed connection header";
      skip = false;
    }
    if (skip && std::fseek(file.get(), long(data_size), SEEK_CUR) != 0) return where + " cannot be skipped";
    at += 8 + uint64_t(header_size) + data_size;
  }
  const auto is_record = [&](uint64_t pos) { return std::binary_search(records.begin(), records.end(), pos); };
  if (index_pos != 0 && !is_record(index_pos)) return "the index position " + std::to_string(index_pos) + " is no record";
  for (uint64_t pos : chunk_positions) {
    if (chunks.count(pos) == 0) return "a chunk position " + std::to_string(pos) + " is no chunk";
  }
  return "";
}

std::string first_chunk_compression(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return "";
  std::string magic(kMagic.size(), '\0');
  if (std::fread(magic.data(), 1, magic.size(), file.get()) != magic.size() || magic != kMagic) return "";
  Fields fields;
  std::string header;
  for (int record = 0; record < 4; ++record) {  // the bag header, then connections or the first chunk
    uint32_t header_size = 0, data_size = 0;
    if (std::fread(&header_size, 1, 4, file.get()) != 4 || header_size > (1u << 20)) return "";
    header.resize(header_size);
    if (std::fread(header.data(), 1, header_size, file.get()) != header_size ||
        std::fread(&data_size, 1, 4, file.get()) != 4 || !parse_fields(header, fields)) {
      return "";
    }
    if (field_value<uint8_t>(fields, "op") == kChunk) return field_text(fields, "compression");
    if (std::fseek(file.get(), long(data_size), SEEK_CUR) != 0) return "";
  }
  return "";
}

}  // namespace canyon::io_detail
