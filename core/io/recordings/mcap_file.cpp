// MCAP files of sensor_msgs/msg/PointCloud2 (CDR) as Recordings, read by hand: Debian 12 packages no MCAP
// library. Opening indexes the file (mcap_index.hpp) and takes the header stamps; a read loads its message's
// chunk, and the last chunk stays cached, as frames are read in order.
#include <algorithm>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/topic_choice.hpp"
#include "core/io/recordings/mcap_index.hpp"
#include "core/io/recordings/recording_formats.hpp"
#include "core/io/recordings/ros2_bag.hpp"

namespace canyon::io_detail {
namespace {

namespace fs = std::filesystem;

// An MCAP file, or the files of a rosbag2 bag stored as MCAP.
struct McapBag {
  fs::path path;
  std::vector<std::unique_ptr<McapSource>> sources;
  std::string message_compression;  // rosbag2's per-message compression: "" or "zstd"

  McapBag(const fs::path& bag, const std::vector<fs::path>& files, std::string compression)
      : path(bag), message_compression(std::move(compression)) {
    for (const auto& f : files) {
      sources.push_back(std::make_unique<McapSource>(f, static_cast<uint32_t>(sources.size())));
    }
  }

  std::string_view payload(const MessageRef& r, const std::string& where, ReadCache& cache, bool prefix = false) const {
    const std::size_t prefix_bytes = prefix && message_compression.empty() ? kCdrStampBytes : 0;
    const std::string_view data = sources[r.file]->payload(r, where, cache, prefix_bytes);
    if (message_compression.empty()) return data;
    const std::string problem = decompress(message_compression, data, 0, false, cache.inflated);
    if (!problem.empty()) throw_file_error(where, problem);
    return cache.inflated;
  }

  // Every channel of every file, merged by topic name in the order they first appear.
  std::vector<std::pair<std::string, std::vector<const ChannelIndex*>>> topics() const {
    std::vector<std::pair<std::string, std::vector<const ChannelIndex*>>> out;
    for (const auto& s : sources) {
      for (const auto& entry : s->channels()) {
        const ChannelIndex& ch = entry.second;  // a named reference: C++17 lambdas cannot capture structured bindings
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& t) { return t.first == ch.topic; });
        if (it == out.end()) it = out.insert(out.end(), {ch.topic, {}});
        it->second.push_back(&ch);
      }
    }
    return out;
  }
};

std::string compressions(const McapBag& bag) {
  std::vector<std::string> kinds;
  for (const auto& s : bag.sources) {
    for (const auto& c : s->chunks()) {
      const std::string k = c.compression.empty() ? "uncompressed" : c.compression;
      if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
    }
  }
  if (kinds.empty()) return "no chunks";
  std::string out;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    out += (k == 0 ? "" : k + 1 == kinds.size() ? " and " : ", ") + kinds[k];
  }
  return out + " chunks";
}

RecordingSummary summarize(const McapBag& bag) {
  RecordingSummary s;
  s.format = "MCAP (" + compressions(bag) + (bag.message_compression.empty() ? "" : ", zstd messages") + ")";
  ReadCache cache;
  for (const auto& src : bag.sources) {
    s.bytes += src->bytes();
    s.notes.insert(s.notes.end(), src->notes().begin(), src->notes().end());
    s.notes.insert(s.notes.end(), src->warnings().begin(), src->warnings().end());
  }
  for (const auto& [name, channels] : bag.topics()) {
    TopicSummary t;
    t.name = name;
    t.type = channels.front()->type;
    const ChannelIndex* first = channels.front();
    uint64_t last = 0;
    for (const ChannelIndex* ch : channels) {
      t.messages += ch->count;
      if (ch->first.log_time < first->first.log_time) first = ch;
      last = std::max(last, ch->last_log);
    }
    if (t.messages != 0) {
      t.first_stamp = ns_to_seconds(first->first.log_time);
      t.last_stamp = ns_to_seconds(last);
    }
    if (t.messages != 0 && is_pointcloud2_type(t.type) && first->encoding == "cdr") {
      const std::string where = message_name(bag.path, name, 0);
      describe_first_message([&] { return bag.payload(first->first, where, cache); }, where, t, s.notes);
    }
    s.topics.push_back(t);
  }
  return s;
}

class McapRecording final : public Recording {
 public:
  McapRecording(const fs::path& path, const std::vector<fs::path>& files, const RecordingOptions& options,
                const std::string& message_compression)
      : Recording(path), bag_(path, files, message_compression) {
    std::vector<BagTopic> listed;
    const auto topics = bag_.topics();
    for (const auto& [name, channels] : topics) {
      listed.push_back({name, channels.front()->type, 0});
      for (const ChannelIndex* ch : channels) listed.back().messages += ch->count;
    }
    topic_ = choose_topic(path_, listed, options.topic);
    for (const auto& [name, channels] : topics) {
      if (name != topic_) continue;
      for (const ChannelIndex* ch : channels) {
        if (!is_pointcloud2_type(ch->type) || ch->encoding != "cdr") {
          throw_file_error(path_, "topic " + topic_ + " has a channel of " + ch->type + " in encoding '" +
                                      ch->encoding + "': canyon reads sensor_msgs/msg/PointCloud2 in cdr");
        }
        refs_.insert(refs_.end(), ch->refs.begin(), ch->refs.end());
      }
    }
    std::stable_sort(refs_.begin(), refs_.end(), [](const auto& a, const auto& b) { return a.log_time < b.log_time; });
    for (std::size_t i = 0; i < refs_.size(); ++i) {
      const std::string where = frame_name(i);
      append_stamp(stamps_,
                   options.record_stamps ? ns_to_seconds(refs_[i].log_time)
                                         : cdr_header_stamp(bag_.payload(refs_[i], where, cache_, true), where),
                   where);
      if (options.on_index) options.on_index(i + 1, refs_.size());
    }
    for (const auto& src : bag_.sources) {
      warnings_.insert(warnings_.end(), src->warnings().begin(), src->warnings().end());
    }
  }

  std::string frame_name(std::size_t i) const override {
    return message_name(path_, topic_, i);
  }
  RecordingSummary summary() const override { return summarize(bag_); }

 protected:
  PointCloud read_frame(std::size_t i, ScanReadReport& report) const override {
    const std::string where = frame_name(i);
    return decode_pointcloud2(parse_cdr_pointcloud2(bag_.payload(refs_[i], where, cache_), where), where, report);
  }

 private:
  McapBag bag_;
  std::string topic_;
  std::vector<MessageRef> refs_;
  mutable ReadCache cache_;
};

}  // namespace

std::unique_ptr<Recording> open_mcap_files(const fs::path& bag, const std::vector<fs::path>& files,
                                           const RecordingOptions& options, const std::string& message_compression) {
  return std::make_unique<McapRecording>(bag, files, options, message_compression);
}

RecordingSummary inspect_mcap_files(const fs::path& bag, const std::vector<fs::path>& files,
                                    const std::string& message_compression) {
  return summarize(McapBag(bag, files, message_compression));
}

std::unique_ptr<Recording> open_mcap(const fs::path& path, const RecordingOptions& options) {
  return open_mcap_files(path, {path}, options, "");
}

RecordingSummary inspect_mcap(const fs::path& path) { return inspect_mcap_files(path, {path}, ""); }

}  // namespace canyon::io_detail
