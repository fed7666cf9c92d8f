// A ROS 1 bag as a Recording: the chosen topic's sensor_msgs/PointCloud2 messages, one frame each.
#include <cmath>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/pointcloud2.hpp"
#include "core/io/recordings/recording_formats.hpp"
#include "core/io/recordings/ros1_messages.hpp"
#include "core/types/error.hpp"

namespace canyon::io_detail {
namespace {

namespace fs = std::filesystem;

// The indexed bag through the library; a bag it cannot open read in record order, with a warning.
std::unique_ptr<Ros1Messages> open_messages(const fs::path& path, std::vector<std::string>& warnings) {
  try {
    return open_indexed_bag(path);
  } catch (const InputError& library_error) {
    std::string cut;
    std::unique_ptr<Ros1Messages> records;
    try {
      records = scan_bag_records(path, cut);
    } catch (const InputError&) {
      throw library_error;
    }
    warnings.push_back("file " + path.string() + ": no usable index (" + library_error.what() +
                       "); read its records in order" + (cut.empty() ? "" : ": " + cut));
    return records;
  }
}

std::string compression_name(const fs::path& path) {
  const std::string c = first_chunk_compression(path);
  return c.empty() ? "ROS 1 bag" : "ROS 1 bag (" + std::string(c == "none" ? "uncompressed" : c) + " chunks)";
}

class Ros1Bag final : public Recording {
 public:
  Ros1Bag(const fs::path& path, const RecordingOptions& options) : Recording(path) {
    messages_ = open_messages(path, warnings_);
    topic_ = choose_topic(path, messages_->topics(), options.topic);
    messages_->select(topic_);
    stamps_.reserve(messages_->size());
    std::string bytes;
    for (std::size_t i = 0; i < messages_->size(); ++i) {
      double stamp = messages_->record_time(i);
      if (!options.record_stamps) {
        messages_->read(i, bytes, frame_name(i));
        stamp = parse_ros1_pointcloud2(bytes, frame_name(i)).stamp();
      }
      if (!stamps_.empty() && stamp < stamps_.back()) {
        throw_file_error(frame_name(i), "header stamp " + std::to_string(stamp) + " before the previous message's " +
                                            std::to_string(stamps_.back()) + " (use the record times: --record-stamps)");
      }
      stamps_.push_back(stamp);
      if (options.on_index) options.on_index(i + 1, messages_->size());
    }
  }

  std::string frame_name(std::size_t i) const override {
    return message_name(path_, topic_, i);
  }

  RecordingSummary summary() const override { return inspect_ros1_bag(path_); }

 protected:
  PointCloud read_frame(std::size_t i, ScanReadReport& report) const override {
    messages_->read(i, bytes_, frame_name(i));
    return decode_pointcloud2(parse_ros1_pointcloud2(bytes_, frame_name(i)), frame_name(i), report);
  }

 private:
  std::unique_ptr<Ros1Messages> messages_;
  std::string topic_;
  mutable std::string bytes_;
};

}  // namespace

std::unique_ptr<Recording> open_ros1_bag(const fs::path& path, const RecordingOptions& options) {
  return std::make_unique<Ros1Bag>(path, options);
}

RecordingSummary inspect_ros1_bag(const fs::path& path) {
  RecordingSummary summary;
  summary.format = compression_name(path);
  std::error_code ec;
  summary.bytes = fs::file_size(path, ec);
  std::unique_ptr<Ros1Messages> messages = open_messages(path, summary.notes);
  std::string bytes;
  for (const BagTopic& t : messages->topics()) {
    TopicSummary topic{t.name, t.type, t.messages};
    messages->select(t.name);
    if (messages->size() > 0) {
      topic.first_stamp = messages->record_time(0);
      topic.last_stamp = messages->record_time(messages->size() - 1);
    }
    if (is_pointcloud2_type(t.type) && messages->size() > 0) {
      const std::string where = message_name(path, t.name, 0);
      messages->read(0, bytes, where);
      const PointCloud2Msg msg = parse_ros1_pointcloud2(bytes, where);
      topic.fields = describe_fields(msg);
      topic.points_first = std::size_t(msg.width) * msg.height;
    }
    summary.topics.push_back(std::move(topic));
  }
  return summary;
}

}  // namespace canyon::io_detail
