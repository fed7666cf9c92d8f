#include "core/io/recordings/mcap_records.hpp"

#include <cstring>

namespace canyon::io_detail::mcap {
namespace {

// Little-endian fields read one after another; a read past the end leaves ok() false and yields zeros.
class Fields {
 public:
  explicit Fields(std::string_view content) : s_(content) {}
  bool ok() const { return ok_; }

  template <typename T>
  T number() {
    T v{};
    if (!take(sizeof(T))) return v;
    std::memcpy(&v, s_.data() + pos_ - sizeof(T), sizeof(T));
    return v;  // canyon's hosts are little-endian, as MCAP is
  }
  std::string_view bytes(uint64_t n) {
    if (!take(n)) return {};
    return s_.substr(pos_ - n, n);
  }
  std::string string() { return std::string(bytes(number<uint32_t>())); }
  std::size_t pos() const { return pos_; }

 private:
  bool take(uint64_t n) {
    if (!ok_ || n > s_.size() - pos_) return ok_ = false;
    pos_ += n;
    return true;
  }
  std::string_view s_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the MCAP reader assumes a little-endian host");

}  // namespace

Record record_header(std::string_view bytes) {
  Record r;
  r.opcode = static_cast<uint8_t>(bytes[0]);
  std::memcpy(&r.length, bytes.data() + 1, 8);
  return r;
}

bool next_record(std::string_view bytes, std::size_t& pos, Record& record, std::string_view& content) {
  if (pos > bytes.size() || bytes.size() - pos < kRecordHeaderBytes) return false;
  const Record r = record_header(bytes.substr(pos));
  if (r.length > bytes.size() - pos - kRecordHeaderBytes) return false;
  record = r;
  content = bytes.substr(pos + kRecordHeaderBytes, r.length);
  pos += kRecordHeaderBytes + r.length;
  return true;
}

bool parse_schema(std::string_view content, Schema& out) {
  Fields f(content);
  out.id = f.number<uint16_t>();
  out.name = f.string();
  return f.ok();
}

bool parse_channel(std::string_view content, Channel& out) {
  Fields f(content);
  out.id = f.number<uint16_t>();
  out.schema_id = f.number<uint16_t>();
  out.topic = f.string();
  out.message_encoding = f.string();
  return f.ok();
}

bool parse_message_header(std::string_view content, MessageHeader& out) {
  Fields f(content);
  out.channel_id = f.number<uint16_t>();
  f.number<uint32_t>();  // sequence
  out.log_time = f.number<uint64_t>();
  f.number<uint64_t>();  // publish time
  return f.ok();
}

bool parse_chunk_header(std::string_view content, ChunkHeader& out) {
  Fields f(content);
  f.number<uint64_t>();  // message start time
  f.number<uint64_t>();  // message end time
  out.uncompressed_size = f.number<uint64_t>();
  out.uncompressed_crc = f.number<uint32_t>();
  out.compression = f.string();
  out.records_size = f.number<uint64_t>();
  out.header_bytes = f.pos();
  return f.ok();
}

bool parse_chunk_index(std::string_view content, ChunkIndex& out) {
  Fields f(content);
  f.number<uint64_t>();  // message start time
  f.number<uint64_t>();  // message end time
  out.chunk_offset = f.number<uint64_t>();
  out.chunk_length = f.number<uint64_t>();
  const std::string_view map = f.bytes(f.number<uint32_t>());  // (u16 channel id, u64 offset) pairs
  if (!f.ok() || map.size() % 10 != 0) return false;
  out.message_index_offsets.resize(map.size() / 10);
  for (std::size_t k = 0; k < out.message_index_offsets.size(); ++k) {
    std::memcpy(&out.message_index_offsets[k].first, map.data() + 10 * k, 2);
    std::memcpy(&out.message_index_offsets[k].second, map.data() + 10 * k + 2, 8);
  }
  out.message_index_length = f.number<uint64_t>();
  return f.ok();
}

bool parse_message_index(std::string_view content, uint16_t& channel_id, std::vector<IndexEntry>& entries) {
  Fields f(content);
  channel_id = f.number<uint16_t>();
  const std::string_view array = f.bytes(f.number<uint32_t>());
  if (!f.ok() || array.size() % 16 != 0) return false;
  entries.resize(array.size() / 16);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    std::memcpy(&entries[k].log_time, array.data() + 16 * k, 8);
    std::memcpy(&entries[k].offset, array.data() + 16 * k + 8, 8);
  }
  return true;
}

bool parse_statistics(std::string_view content, uint64_t& message_count) {
  Fields f(content);
  message_count = f.number<uint64_t>();
  return f.ok();
}

bool parse_footer(std::string_view content, uint64_t& summary_start) {
  Fields f(content);
  summary_start = f.number<uint64_t>();
  return f.ok();
}

}  // namespace canyon::io_detail::mcap
