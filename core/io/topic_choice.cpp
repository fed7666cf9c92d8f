#include "core/io/detail/topic_choice.hpp"

#include "core/io/detail/file_bytes.hpp"

namespace canyon::io_detail {
namespace {

std::string listing(const std::vector<BagTopic>& topics, bool pointcloud2_only) {
  std::string out;
  for (const auto& t : topics) {
    if (pointcloud2_only && !is_pointcloud2_type(t.type)) continue;
    out += (out.empty() ? "" : ", ") + t.name + " (" + t.type + ", " + std::to_string(t.messages) + " messages)";
  }
  return out.empty() ? "none" : out;
}

}  // namespace

bool is_pointcloud2_type(const std::string& type) {
  return type == "sensor_msgs/PointCloud2" || type == "sensor_msgs/msg/PointCloud2";
}

std::string choose_topic(const std::filesystem::path& file, const std::vector<BagTopic>& topics,
                         const std::string& requested) {
  if (!requested.empty()) {
    for (const auto& t : topics) {
      if (t.name != requested) continue;
      if (!is_pointcloud2_type(t.type)) {
        throw_file_error(file, "topic " + requested + " carries " + t.type + ", not sensor_msgs/PointCloud2");
      }
      return t.name;
    }
    throw_file_error(file, "no topic " + requested + " (topics: " + listing(topics, false) + ")");
  }
  std::vector<const BagTopic*> clouds;
  for (const auto& t : topics) {
    if (is_pointcloud2_type(t.type)) clouds.push_back(&t);
  }
  if (clouds.empty()) throw_file_error(file, "no sensor_msgs/PointCloud2 topic (topics: " + listing(topics, false) + ")");
  if (clouds.size() > 1) {
    throw_file_error(file, "several PointCloud2 topics, choose one with --topic: " + listing(topics, true));
  }
  return clouds[0]->name;
}

std::string message_name(const std::filesystem::path& file, const std::string& topic, std::size_t index) {
  return file.string() + ", topic " + topic + ", message " + std::to_string(index);
}

}  // namespace canyon::io_detail
