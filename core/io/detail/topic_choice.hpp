#pragma once
// Which topic of a bag a run reads: the one asked for, else the only PointCloud2 topic. Shared by the ROS 1,
// MCAP and rosbag2 readers so the three say the same thing when the choice fails.
#include <filesystem>
#include <string>
#include <vector>

namespace canyon::io_detail {

struct BagTopic {
  std::string name;
  std::string type;  // as the bag spells it: "sensor_msgs/PointCloud2" (ROS 1) or "sensor_msgs/msg/PointCloud2"
  std::size_t messages = 0;
};

bool is_pointcloud2_type(const std::string& type);

// The chosen topic's name. Throws InputError naming `file` when `requested` is absent (listing the topics), is
// not a PointCloud2 topic, or is empty while the bag holds no or several PointCloud2 topics (listing them).
std::string choose_topic(const std::filesystem::path& file, const std::vector<BagTopic>& topics,
                         const std::string& requested);

// "FILE, topic T, message i": how every bag reader names a message in errors.
std::string message_name(const std::filesystem::path& file, const std::string& topic, std::size_t index);

}  // namespace canyon::io_detail
