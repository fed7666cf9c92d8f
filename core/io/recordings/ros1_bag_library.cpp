// An indexed ROS 1 bag through Debian's rosbag_storage, which reads the index at the end of the file and
// then one chunk per message read.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/serialization.h>

#include <map>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/recordings/ros1_messages.hpp"

namespace canyon::io_detail {
namespace {

class LibraryMessages final : public Ros1Messages {
 public:
  explicit LibraryMessages(const std::filesystem::path& path) : path_(path) {
    const std::string problem = index_problem(path, largest_chunk_);
    if (!problem.empty()) throw_file_error(path, "an index rosbag_storage cannot be given: " + problem);
    try {
      bag_.open(path.string(), rosbag::bagmode::Read);
      rosbag::View all(bag_);
      std::map<std::string, BagTopic> by_name;
      for (const rosbag::ConnectionInfo* c : all.getConnections()) by_name[c->topic] = {c->topic, c->datatype, 0};
      for (const rosbag::MessageInstance& m : all) ++by_name[m.getTopic()].messages;
      for (auto& [name, topic] : by_name) topics_.push_back(topic);
    } catch (const std::exception& e) {  // rosbag::BagException, and ros::Time's range error on a bad index time
      throw_file_error(path, std::string("rosbag_storage cannot read it: ") + e.what());
    }
  }

  std::vector<BagTopic> topics() const override { return topics_; }

  void select(const std::string& topic) override {
    messages_.clear();
    try {
      rosbag::View view(bag_, rosbag::TopicQuery(topic));
      for (const rosbag::MessageInstance& m : view) messages_.push_back(m);
    } catch (const std::exception& e) {
      throw_file_error(path_, "topic " + topic + ": " + e.what());
    }
  }

  std::size_t size() const override { return messages_.size(); }
  double record_time(std::size_t i) const override { return messages_[i].getTime().toSec(); }

  void read(std::size_t i, std::string& out, const std::string& where) override {
    try {
      // The size is the record's own word: bounded by the chunk it lies in before anything is allocated for it.
      const uint32_t size = messages_[i].size();
      if (size > largest_chunk_) {
        throw std::runtime_error("a message of " + std::to_string(size) + " bytes, more than any chunk holds");
      }
      out.resize(size);
      ros::serialization::OStream stream(reinterpret_cast<uint8_t*>(out.data()), static_cast<uint32_t>(out.size()));
      messages_[i].write(stream);
    } catch (const std::exception& e) {  // rosbag::BagException, ros::serialization::StreamOverrunException, the size
      throw_file_error(where, std::string("rosbag_storage: ") + e.what());
    }
  }

 private:
  std::filesystem::path path_;
  rosbag::Bag bag_;
  std::vector<BagTopic> topics_;
  std::vector<rosbag::MessageInstance> messages_;
  std::size_t largest_chunk_ = 0;
};

}  // namespace

std::unique_ptr<Ros1Messages> open_indexed_bag(const std::filesystem::path& path) {
  return std::make_unique<LibraryMessages>(path);
}

}  // namespace canyon::io_detail
