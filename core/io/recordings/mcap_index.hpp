#pragma once
// One MCAP file and the index of its messages, built on opening: from the summary section's chunk and message
// indexes when the file has them, else by walking the data section's records (one chunk decompressed at a
// time), which also reads a file cut off mid-write up to the cut. Per message the index keeps its chunk and
// offset, never its bytes.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/recordings/mcap_records.hpp"

namespace canyon::io_detail {

constexpr uint32_t kUnchunked = UINT32_MAX;

// Reads at offsets (pread), so that const readers share no file position.
class PositionalFile {
 public:
  explicit PositionalFile(const std::filesystem::path& path);
  ~PositionalFile();
  PositionalFile(const PositionalFile&) = delete;
  PositionalFile& operator=(const PositionalFile&) = delete;

  uint64_t size() const { return size_; }
  // Up to n bytes at `offset` into out, fewer where the file ends.
  void read(uint64_t offset, uint64_t n, std::string& out) const;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

struct ChunkRef {
  uint64_t offset = 0;          // of the Chunk record
  uint64_t records_offset = 0;  // of its (compressed) records
  uint64_t records_size = 0;    // present in the file: less than stated when the file is cut off
  uint64_t uncompressed_size = 0;
  uint32_t crc = 0;
  std::string compression;
  bool cut = false;
};

struct MessageRef {
  uint32_t file = 0;  // which file of a split rosbag2 bag
  uint32_t chunk = kUnchunked;
  uint64_t offset = 0;  // of the Message record: in its chunk's records, or in the file when unchunked
  uint64_t log_time = 0;
};

struct ChannelIndex {
  std::string topic, type, encoding;
  uint64_t count = 0;
  MessageRef first{0, kUnchunked, 0, UINT64_MAX};  // the earliest
  uint64_t last_log = 0;
  std::vector<MessageRef> refs;  // kept for PointCloud2 channels only
};

// The buffers a reader fills, the last chunk it decompressed among them; one per reading thread.
struct ReadCache {
  uint32_t file = kUnchunked, chunk = kUnchunked;
  std::string records, compressed, record, inflated;
};

class McapSource {
 public:
  // `number` tells this file's messages from those of the bag's other files. Throws InputError naming the
  // file when it is not an MCAP file or its index or a chunk is corrupt.
  McapSource(const std::filesystem::path& path, uint32_t number);

  const std::filesystem::path& path() const { return path_; }
  uint64_t bytes() const { return file_.size(); }
  const std::map<uint16_t, ChannelIndex>& channels() const { return channels_; }
  const std::vector<ChunkRef>& chunks() const { return chunks_; }
  const std::vector<std::string>& notes() const { return notes_; }        // how it was indexed, when unusual
  const std::vector<std::string>& warnings() const { return warnings_; }  // the cut, when cut off

  // Message r's payload; with prefix_bytes, at least its first prefix_bytes, reading no more than that of an
  // uncompressed file. `where` names the message in errors.
  std::string_view payload(const MessageRef& r, const std::string& where, ReadCache& cache,
                           std::size_t prefix_bytes = 0) const;

 private:
  bool index_from_summary();
  void index_linearly();
  bool chunk_at(uint64_t offset, ChunkRef& c) const;
  void index_chunk(uint32_t chunk);
  bool add_message(uint16_t channel, const MessageRef& r);
  void add_channel(const mcap::Channel& c);
  const std::string& chunk_records(uint32_t chunk, const std::string& where, ReadCache& cache) const;
  uint64_t record_length(uint64_t offset, const std::string& where) const;
  void note(const std::string& what) { notes_.push_back("file " + path_.string() + ": " + what); }

  std::filesystem::path path_;
  PositionalFile file_;
  uint32_t number_;
  std::map<uint16_t, std::string> schemas_;  // id: the message type
  std::map<uint16_t, ChannelIndex> channels_;
  std::vector<ChunkRef> chunks_;
  std::vector<std::string> notes_, warnings_;
  uint64_t messages_ = 0;
  ReadCache index_cache_;
};

}  // namespace canyon::io_detail
