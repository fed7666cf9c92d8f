#pragma once
// The records of an MCAP file (https://mcap.dev/spec), parsed by hand: Debian 12 packages no MCAP library.
// A record is an opcode (u8), a content length (u64) and the content; numbers are little-endian, strings and
// byte arrays carry a u32 length (a chunk's records a u64 one). Only what canyon reads is kept of each record.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace canyon::io_detail::mcap {

enum Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0b,
  kDataEnd = 0x0f,
};

constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};
constexpr std::size_t kRecordHeaderBytes = 9;    // opcode, content length
constexpr std::size_t kMessageHeaderBytes = 22;  // channel id u16, sequence u32, log time u64, publish time u64
constexpr std::size_t kFooterBytes = kRecordHeaderBytes + 20;

struct Record {
  uint8_t opcode = 0;
  uint64_t length = 0;  // of the content
};
// The record header at bytes[0..9).
Record record_header(std::string_view bytes);

// The next complete record of `bytes` at `pos` (advanced past it); false at the end or when the record runs
// past the end of `bytes`.
bool next_record(std::string_view bytes, std::size_t& pos, Record& record, std::string_view& content);

struct Schema {
  uint16_t id = 0;
  std::string name;  // the message type, "sensor_msgs/msg/PointCloud2"
};
struct Channel {
  uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
};
struct MessageHeader {
  uint16_t channel_id = 0;
  uint64_t log_time = 0;
};
struct ChunkHeader {
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;  // 0: not stored
  std::string compression;
  uint64_t records_size = 0;     // compressed
  std::size_t header_bytes = 0;  // content bytes before the records
};
struct ChunkIndex {
  uint64_t chunk_offset = 0, chunk_length = 0;
  std::vector<std::pair<uint16_t, uint64_t>> message_index_offsets;  // channel id, file offset
  uint64_t message_index_length = 0;
};
struct IndexEntry {
  uint64_t log_time = 0, offset = 0;  // offset of the Message record in the chunk's decompressed records
};

// Each returns false when the content is shorter than its fields. parse_chunk_header needs only the start of
// a chunk's content (up to its records).
bool parse_schema(std::string_view content, Schema& out);
bool parse_channel(std::string_view content, Channel& out);
bool parse_message_header(std::string_view content, MessageHeader& out);
bool parse_chunk_header(std::string_view content, ChunkHeader& out);
bool parse_chunk_index(std::string_view content, ChunkIndex& out);
bool parse_message_index(std::string_view content, uint16_t& channel_id, std::vector<IndexEntry>& entries);
bool parse_statistics(std::string_view content, uint64_t& message_count);
bool parse_footer(std::string_view content, uint64_t& summary_start);

// Bytes before a chunk's records: 3 u64, a u32, the compression string (u32 length) and the records' u64 length.
constexpr std::size_t kChunkHeaderFixedBytes = 3 * 8 + 4 + 4 + 8;

}  // namespace canyon::io_detail::mcap
