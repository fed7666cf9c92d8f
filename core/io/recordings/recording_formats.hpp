#pragma once
// One open and one inspect function per recording format; core/io/recording.cpp picks one by path.
#include <filesystem>
#include <memory>

#include "core/io/recording.hpp"

namespace canyon::io_detail {

std::unique_ptr<Recording> open_ros1_bag(const std::filesystem::path& path, const RecordingOptions& options);
RecordingSummary inspect_ros1_bag(const std::filesystem::path& path);

std::unique_ptr<Recording> open_velodyne_pcap(const std::filesystem::path& path, const RecordingOptions& options);
RecordingSummary inspect_velodyne_pcap(const std::filesystem::path& path);

// MCAP files (core/io/recordings/mcap_file.cpp).
std::unique_ptr<Recording> open_mcap(const std::filesystem::path& path, const RecordingOptions& options);
RecordingSummary inspect_mcap(const std::filesystem::path& path);
// rosbag2 bags: a directory holding metadata.yaml (sqlite3 or MCAP storage) or a lone .db3 file
// (core/io/recordings/rosbag2_sqlite.cpp).
bool is_rosbag2_directory(const std::filesystem::path& path);
std::unique_ptr<Recording> open_rosbag2(const std::filesystem::path& path, const RecordingOptions& options);
RecordingSummary inspect_rosbag2(const std::filesystem::path& path);

}  // namespace canyon::io_detail
