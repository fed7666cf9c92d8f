#include "core/io/recordings/mcap_index.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/topic_choice.hpp"
#include "core/io/recordings/ros2_bag.hpp"

namespace canyon::io_detail {
namespace {

namespace fs = std::filesystem;

std::string at_byte(uint64_t offset) { return "byte " + std::to_string(offset); }

// The payload of the Message record at the start of `bytes`, checked against the index entry; a prefix read
// may end inside the payload.
std::string_view message_in(std::string_view bytes, const MessageRef& r, const std::string& where, bool prefix) {
  if (bytes.size() < mcap::kRecordHeaderBytes) throw_file_error(where, "the message record is cut off");
  const mcap::Record rec = mcap::record_header(bytes);
  mcap::MessageHeader h;
  const std::string_view content = bytes.substr(mcap::kRecordHeaderBytes);
  if (rec.opcode != mcap::kMessage || rec.length < mcap::kMessageHeaderBytes ||
      !mcap::parse_message_header(content, h) || h.log_time != r.log_time) {
    throw_file_error(where, "the index does not point at this message's record: corrupt index");
  }
  if (!prefix && rec.length > content.size()) throw_file_error(where, "the message record runs past its end");
  return content.substr(mcap::kMessageHeaderBytes, rec.length - mcap::kMessageHeaderBytes);
}

}  // namespace

PositionalFile::PositionalFile(const fs::path& path) : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
  if (fd_ < 0) throw_file_error(path, std::string("cannot open: ") + std::strerror(errno));
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  if (end < 0) throw_file_error(path, std::string("cannot read: ") + std::strerror(errno));
  size_ = static_cast<uint64_t>(end);
}

PositionalFile::~PositionalFile() { ::close(fd_); }

void PositionalFile::read(uint64_t offset, uint64_t n, std::string& out) const {
  out.resize(offset >= size_ ? 0 : std::min(n, size_ - offset));
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t got = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw_file_error(path_, std::string("cannot read: ") + std::strerror(errno));
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  out.resize(done);
}

McapSource::McapSource(const fs::path& path, uint32_t number) : path_(path), file_(path), number_(number) {
  std::string magic;
  file_.read(0, mcap::kMagic.size(), magic);
  if (magic != mcap::kMagic) throw_file_error(path, "not an MCAP file (no MCAP magic at its start)");
  if (!index_from_summary()) index_linearly();
}

std::string_view McapSource::payload(const MessageRef& r, const std::string& where, ReadCache& cache,
                                     std::size_t prefix_bytes) const {
  const ChunkRef* c = r.chunk == kUnchunked ? nullptr : &chunks_.at(r.chunk);
  if (c == nullptr || (prefix_bytes != 0 && c->compression.empty())) {
    const uint64_t base = c == nullptr ? 0 : c->records_offset;
    const uint64_t limit = c == nullptr ? file_.size() : c->records_size;
    if (r.offset >= limit) throw_file_error(where, "the index points past the end of its chunk: corrupt index");
    const uint64_t want = prefix_bytes != 0 ? mcap::kRecordHeaderBytes + mcap::kMessageHeaderBytes + prefix_bytes
                                            : record_length(base + r.offset, where);
    file_.read(base + r.offset, std::min(want, limit - r.offset), cache.record);
    return message_in(cache.record, r, where, prefix_bytes != 0);
  }
  const std::string& records = chunk_records(r.chunk, where, cache);
  if (r.offset >= records.size()) throw_file_error(where, "the index points past the end of its chunk: corrupt index");
  return message_in(std::string_view(records).substr(r.offset), r, where, false);
}

uint64_t McapSource::record_length(uint64_t offset, const std::string& where) const {
  std::string head;
  file_.read(offset, mcap::kRecordHeaderBytes, head);
  if (head.size() < mcap::kRecordHeaderBytes) {
    throw_file_error(where, "the message record at " + at_byte(offset) + " is cut off");
  }
  return mcap::kRecordHeaderBytes + mcap::record_header(head).length;
}

void McapSource::add_channel(const mcap::Channel& c) {
  if (channels_.count(c.id) != 0) return;  // channels repeat in every chunk and in the summary
  ChannelIndex& ch = channels_[c.id];
  ch.topic = c.topic;
  ch.encoding = c.message_encoding;
  const auto schema = schemas_.find(c.schema_id);
  ch.type = schema == schemas_.end() ? "(no schema)" : schema->second;
}

bool McapSource::add_message(uint16_t channel, const MessageRef& r) {
  const auto it = channels_.find(channel);
  if (it == channels_.end()) return false;
  ChannelIndex& ch = it->second;
  ++ch.count;
  ++messages_;
  if (r.log_time < ch.first.log_time) ch.first = r;
  ch.last_log = std::max(ch.last_log, r.log_time);
  if (is_pointcloud2_type(ch.type)) ch.refs.push_back(r);
  return true;
}

// The chunk record at `offset`; false when there is none or its header is cut off.
bool McapSource::chunk_at(uint64_t offset, ChunkRef& c) const {
  std::string head;
  constexpr std::size_t kLongestCompressionName = 64;
  file_.read(offset, mcap::kRecordHeaderBytes + mcap::kChunkHeaderFixedBytes + kLongestCompressionName, head);
  mcap::ChunkHeader h;
  if (head.size() < mcap::kRecordHeaderBytes || mcap::record_header(head).opcode != mcap::kChunk ||
      !mcap::parse_chunk_header(std::string_view(head).substr(mcap::kRecordHeaderBytes), h)) {
    return false;
  }
  c.offset = offset;
  c.records_offset = offset + mcap::kRecordHeaderBytes + h.header_bytes;
  const uint64_t present = file_.size() - std::min(file_.size(), c.records_offset);
  c.cut = h.records_size > present;
  c.records_size = std::min(h.records_size, present);
  // Point clouds compress a few times at best; a stated size far beyond what the stored bytes could hold is a
  // corrupt header, refused before allocating for it. The bound uses the bytes present (at most the file's size,
  // so it cannot overflow); a cut chunk decodes only those, so its stated size is capped, not refused.
  const uint64_t most = 1024 * c.records_size + (uint64_t{64} << 20);
  if (!c.cut && h.uncompressed_size > most) {
    throw_file_error(path_, "the chunk at " + at_byte(offset) + " states " + std::to_string(h.uncompressed_size) +
                                " bytes decompressed from " + std::to_string(h.records_size) + ": corrupt chunk");
  }
  c.uncompressed_size = std::min(h.uncompressed_size, most);
  c.crc = h.uncompressed_crc;
  c.compression = h.compression;
  return true;
}

const std::string& McapSource::chunk_records(uint32_t chunk, const std::string& where, ReadCache& cache) const {
  if (cache.file == number_ && cache.chunk == chunk) return cache.records;
  cache.chunk = kUnchunked;
  const ChunkRef& c = chunks_.at(chunk);
  auto fail = [&](const std::string& problem) {
    throw_file_error(where, "the chunk at " + at_byte(c.offset) + " (" +
                                (c.compression.empty() ? std::string("uncompressed") : c.compression) +
                                "): " + problem);
  };
  if (c.compression.empty()) {
    file_.read(c.records_offset, c.records_size, cache.records);
    if (!c.cut && c.records_size != c.uncompressed_size) {
      fail("holds " + std::to_string(c.records_size) + " bytes but states " + std::to_string(c.uncompressed_size));
    }
  } else {
    file_.read(c.records_offset, c.records_size, cache.compressed);
    const std::string problem = decompress(c.compression, cache.compressed, c.uncompressed_size, c.cut, cache.records);
    if (!problem.empty()) fail(problem);
  }
  if (!c.cut && c.crc != 0) {
    const auto crc =
        static_cast<uint32_t>(crc32_z(0, reinterpret_cast<const Bytef*>(cache.records.data()), cache.records.size()));
    if (crc != c.crc) fail("CRC mismatch (stored " + std::to_string(c.crc) + ", computed " + std::to_string(crc) + ")");
  }
  cache.file = number_;
  cache.chunk = chunk;
  return cache.records;
}

bool McapSource::index_from_summary() {
  const uint64_t size = file_.size();
  std::string tail;
  if (size < 2 * mcap::kMagic.size() + mcap::kFooterBytes) return false;
  const uint64_t footer_at = size - mcap::kMagic.size() - mcap::kFooterBytes;
  file_.read(footer_at, mcap::kFooterBytes + mcap::kMagic.size(), tail);
  uint64_t summary_start = 0;
  // Without a footer the file was cut off: the linear walk finds where.
  if (tail.substr(mcap::kFooterBytes) != mcap::kMagic || mcap::record_header(tail).opcode != mcap::kFooter ||
      !mcap::parse_footer(std::string_view(tail).substr(mcap::kRecordHeaderBytes), summary_start)) {
    note("no footer (cut off, or still being written): indexed by reading the whole file");
    return false;
  }
  if (summary_start == 0 || summary_start < mcap::kMagic.size() || summary_start > footer_at) {
    note("no summary section: indexed by reading the whole file");
    return false;
  }
  std::string summary;
  file_.read(summary_start, footer_at - summary_start, summary);
  std::vector<mcap::Channel> channels;
  std::vector<mcap::ChunkIndex> chunk_indexes;
  bool have_statistics = false;
  uint64_t stated_messages = 0;
  std::size_t pos = 0;
  mcap::Record rec;
  std::string_view content;
  while (mcap::next_record(summary, pos, rec, content)) {
    bool ok = true;
    if (rec.opcode == mcap::kSchema) {
      mcap::Schema s;
      ok = mcap::parse_schema(content, s);
      schemas_[s.id] = s.name;
    } else if (rec.opcode == mcap::kChannel) {
      channels.emplace_back();
      ok = mcap::parse_channel(content, channels.back());
    } else if (rec.opcode == mcap::kChunkIndex) {
      chunk_indexes.emplace_back();
      ok = mcap::parse_chunk_index(content, chunk_indexes.back());
    } else if (rec.opcode == mcap::kStatistics) {
      ok = have_statistics = mcap::parse_statistics(content, stated_messages);
    }
    if (!ok) {
      throw_file_error(path_, "malformed record (opcode " + std::to_string(rec.opcode) + ") in the summary section");
    }
  }
  for (const auto& c : channels) add_channel(c);
  std::sort(chunk_indexes.begin(), chunk_indexes.end(),
            [](const auto& a, const auto& b) { return a.chunk_offset < b.chunk_offset; });
  std::string reason;
  if (!have_statistics && chunk_indexes.empty()) reason = "the summary section holds no chunk index";
  std::string block;
  std::vector<mcap::IndexEntry> entries;
  for (const auto& ci : chunk_indexes) {
    const auto chunk = static_cast<uint32_t>(chunks_.size());
    chunks_.emplace_back();
    if (!chunk_at(ci.chunk_offset, chunks_.back())) {
      throw_file_error(path_, "no chunk record at " + at_byte(ci.chunk_offset) + ", where the chunk index points");
    }
    if (ci.message_index_offsets.empty()) continue;
    uint64_t first = UINT64_MAX;
    for (const auto& [channel, offset] : ci.message_index_offsets) first = std::min(first, offset);
    file_.read(first, ci.message_index_length, block);
    std::size_t p = 0;
    while (mcap::next_record(block, p, rec, content)) {
      uint16_t channel = 0;
      if (rec.opcode != mcap::kMessageIndex || !mcap::parse_message_index(content, channel, entries)) continue;
      for (const auto& e : entries) {
        if (!add_message(channel, {number_, chunk, e.offset, e.log_time})) {
          reason = "a message index names channel " + std::to_string(channel) + ", which the summary does not define";
        }
      }
    }
  }
  if (reason.empty() && have_statistics && messages_ != stated_messages) {
    reason = "the summary's message indexes list " + std::to_string(messages_) + " of its " +
             std::to_string(stated_messages) + " messages";
  }
  if (!reason.empty()) {
    note(reason + ": indexed by reading the whole file");
    channels_.clear();
    chunks_.clear();
    messages_ = 0;
    return false;
  }
  return true;
}

void McapSource::index_chunk(uint32_t chunk) {
  const ChunkRef c = chunks_[chunk];
  const std::string& records = chunk_records(chunk, path_.string(), index_cache_);
  std::size_t pos = 0;
  mcap::Record rec;
  std::string_view content;
  for (std::size_t at = 0; mcap::next_record(records, pos, rec, content); at = pos) {
    mcap::Schema s;
    mcap::Channel ch;
    mcap::MessageHeader m;
    if (rec.opcode == mcap::kSchema && mcap::parse_schema(content, s)) schemas_[s.id] = s.name;
    if (rec.opcode == mcap::kChannel && mcap::parse_channel(content, ch)) add_channel(ch);
    if (rec.opcode == mcap::kMessage && mcap::parse_message_header(content, m)) {
      if (!add_message(m.channel_id, {number_, chunk, at, m.log_time})) {
        throw_file_error(path_, "a message in the chunk at " + at_byte(c.offset) + " names channel " +
                                    std::to_string(m.channel_id) + ", which no channel record defines before it");
      }
    }
  }
  if (pos != records.size() && !c.cut) {
    throw_file_error(
        path_, "the chunk at " + at_byte(c.offset) + " holds a malformed record at its byte " + std::to_string(pos));
  }
}

void McapSource::index_linearly() {
  const uint64_t size = file_.size();
  std::string buf;
  uint64_t pos = mcap::kMagic.size();
  auto cut_off = [&](uint64_t record) {
    const std::string where = record == size ? "with no Data End record" : "inside the record at " + at_byte(record);
    warnings_.push_back("file " + path_.string() + ": cut off at byte " + std::to_string(size) + ", " + where +
                        " (written until it stopped?): the " + std::to_string(messages_) +
                        " complete messages before the cut are read");
  };
  for (;;) {
    if (size - pos < mcap::kRecordHeaderBytes) {
      cut_off(pos);
      return;
    }
    file_.read(pos, mcap::kRecordHeaderBytes + mcap::kMessageHeaderBytes, buf);
    const mcap::Record rec = mcap::record_header(buf);
    if (rec.opcode == mcap::kDataEnd || rec.opcode == mcap::kFooter) return;
    const bool cut = rec.length > size - pos - mcap::kRecordHeaderBytes;
    if (cut && rec.opcode != mcap::kChunk) {
      cut_off(pos);
      return;
    }
    if (rec.opcode == mcap::kSchema || rec.opcode == mcap::kChannel) {
      file_.read(pos + mcap::kRecordHeaderBytes, rec.length, buf);
      mcap::Schema s;
      mcap::Channel c;
      const bool ok = rec.opcode == mcap::kSchema ? mcap::parse_schema(buf, s) : mcap::parse_channel(buf, c);
      if (!ok) throw_file_error(path_, "malformed record at " + at_byte(pos));
      if (rec.opcode == mcap::kSchema) schemas_[s.id] = s.name;
      if (rec.opcode == mcap::kChannel) add_channel(c);
    } else if (rec.opcode == mcap::kMessage) {
      mcap::MessageHeader m;
      if (!mcap::parse_message_header(std::string_view(buf).substr(mcap::kRecordHeaderBytes), m) ||
          !add_message(m.channel_id, {number_, kUnchunked, pos, m.log_time})) {
        throw_file_error(path_, "the message at " + at_byte(pos) + " is malformed or names an undefined channel");
      }
    } else if (rec.opcode == mcap::kChunk) {
      chunks_.emplace_back();
      if (!chunk_at(pos, chunks_.back())) {
        chunks_.pop_back();
        if (cut) return cut_off(pos);
        throw_file_error(path_, "malformed chunk record at " + at_byte(pos));
      }
      index_chunk(static_cast<uint32_t>(chunks_.size() - 1));
      if (cut) {
        cut_off(pos);
        return;
      }
    }
    pos += mcap::kRecordHeaderBytes + rec.length;
  }
}

}  // namespace canyon::io_detail
