#pragma once
// The messages of one ROS 1 bag topic, in time order, as raw serialised bytes. Two sources: Debian's
// rosbag_storage for an indexed bag, and a reader of the records in file order for a bag without a usable index
// (a recording cut off mid-write), which the library refuses and its C++ API cannot reindex.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/io/detail/topic_choice.hpp"

namespace canyon::io_detail {

class Ros1Messages {
 public:
  virtual ~Ros1Messages() = default;
  // Every topic with its type and message count.
  virtual std::vector<BagTopic> topics() const = 0;
  // Restricts size/record_time/read to one topic's messages.
  virtual void select(const std::string& topic) = 0;
  virtual std::size_t size() const = 0;
  virtual double record_time(std::size_t i) const = 0;  // seconds, when the bag recorded it
  // The message's serialised bytes into `out` (replaced); errors name `where`.
  virtual void read(std::size_t i, std::string& out, const std::string& where) = 0;
};

// No chunk canyon reads holds more than this uncompressed (rosbag writes 768 KiB chunks, or one message's worth):
// a larger size is a corrupt record, refused before allocating for it.
constexpr std::size_t kMaxChunkBytes = std::size_t{1} << 30;

// Why the bag's index must not be handed to rosbag_storage, which trusts every length and position it reads (a
// corrupt one makes it allocate gigabytes or read past its buffers); "" when it may, or when the file cannot be read.
// Reads the record headers and index records only, never chunk data. Sets `largest_chunk` (uncompressed bytes).
std::string index_problem(const std::filesystem::path& path, std::size_t& largest_chunk);

// Throws InputError naming the file and quoting rosbag_storage when the library cannot open it, or index_problem.
std::unique_ptr<Ros1Messages> open_indexed_bag(const std::filesystem::path& path);

// Reads the records in file order, decompressing one chunk at a time (none, bz2, lz4). Stops at the first record
// cut off by the end of the file, and says where in `warning`. Throws InputError when the file is not a
// ROS 1 bag (v2.0) or holds no complete message.
std::unique_ptr<Ros1Messages> scan_bag_records(const std::filesystem::path& path, std::string& warning);

// The compression of the first chunk ("none", "bz2", "lz4"), read from its record header; "" when there is none.
std::string first_chunk_compression(const std::filesystem::path& path);

}  // namespace canyon::io_detail
