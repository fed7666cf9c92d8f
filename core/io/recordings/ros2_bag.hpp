#pragma once
// What the MCAP and rosbag2 sqlite3 readers share: chunk and message decompression, the header stamp of a CDR
// message, the first message's layout for `canyon inspect`, and the check that stamps never decrease.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/detail/pointcloud2.hpp"
#include "core/io/recording.hpp"

namespace canyon::io_detail {

// Decompresses `in` ("zstd", or "lz4": the LZ4 frame format) into `out`. `expected` is the decompressed size
// when the container states it (then it must match), else 0. A `cut` input is the start of the compressed
// data only (a file cut off mid-write): what its complete blocks hold is kept. Returns "" or the problem.
std::string decompress(const std::string& compression, std::string_view in, std::size_t expected, bool cut,
                       std::string& out);

// header.stamp of a CDR message that starts with a std_msgs/Header; its first 12 bytes suffice.
double cdr_header_stamp(std::string_view message, const std::string& where);
constexpr std::size_t kCdrStampBytes = 12;

// A PointCloud2 topic's fields and point count, from its first message (CDR, as `payload` reads it); a message
// that cannot be read or parsed becomes a note instead.
void describe_first_message(const std::function<std::string_view()>& payload, const std::string& where,
                            TopicSummary& topic, std::vector<std::string>& notes);

// A bag's nanosecond time in seconds, as a header stamp's sec and nanosec become one.
inline double ns_to_seconds(uint64_t ns) {
  return static_cast<double>(ns / 1000000000) + static_cast<double>(ns % 1000000000) * 1e-9;
}

// Appends a frame's stamp. Frames come in the bag's receive order, and a header stamp before the previous one
// (a driver restamping) is refused as the ROS 1 reader refuses it, naming `where`.
void append_stamp(std::vector<double>& stamps, double stamp, const std::string& where);

// The files of a rosbag2 bag stored as MCAP, read as one recording (core/io/recordings/mcap_file.cpp).
// message_compression: "zstd" when metadata.yaml says the messages are compressed one by one, else "".
std::unique_ptr<Recording> open_mcap_files(const std::filesystem::path& bag,
                                           const std::vector<std::filesystem::path>& files,
                                           const RecordingOptions& options, const std::string& message_compression);
RecordingSummary inspect_mcap_files(const std::filesystem::path& bag, const std::vector<std::filesystem::path>& files,
                                    const std::string& message_compression);

}  // namespace canyon::io_detail
