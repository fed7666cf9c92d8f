#pragma once
// A recording: one file holding many scans (a ROS 1 bag, an MCAP file, a Velodyne pcap) or a rosbag2
// directory. Opening indexes the frames (one pass over the file's records, constant memory); read(i)
// decodes one frame, so a multi-GB recording never sits in memory whole.
//
// Formats, by path: `.bag` ROS 1 (uncompressed, bz2 or lz4 chunks); `.mcap` MCAP (chunks uncompressed, zstd
// or lz4, with or without a summary); a directory with metadata.yaml and `.db3` files, or a `.db3` file, a
// rosbag2 sqlite3 bag; `.pcap` a Velodyne packet capture (HDL-32E, VLP-16, VLP-32C). Bags carry
// sensor_msgs/PointCloud2 messages in any field layout; see core/io/detail/pointcloud2.hpp.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/io/scan_io.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon {

struct RecordingOptions {
  std::string topic;           // bags: empty takes the only PointCloud2 topic (several: an error listing them)
  bool record_stamps = false;  // bags: stamps from the record (receive) time instead of the message header
  std::string velodyne_model;  // pcap: empty detects it from the data; else "hdl32e", "vlp16" or "vlp32c"
  double cut_azimuth_deg = 0.0;  // pcap: a frame starts where the azimuth passes this angle (0: where it wraps)
  // Called while opening indexes the frames (a pass over a long recording takes a while): done of total messages.
  std::function<void(std::size_t done, std::size_t total)> on_index;
};

// What a recording holds, for `canyon inspect`: every topic (or the sensor stream of a pcap), not only the one
// a run would read.
struct TopicSummary {
  std::string name;  // the topic, or "velodyne" for a pcap
  std::string type;  // "sensor_msgs/PointCloud2", or the detected Velodyne model
  std::size_t messages = 0;  // messages, or frames for a pcap
  double first_stamp = 0.0, last_stamp = 0.0;  // seconds
  std::string fields;  // of the first message, "x:F4@0 y:F4@4 ..."; empty when not a point cloud
  std::size_t points_first = 0;  // points in the first message (width x height), 0 when not a point cloud
};

struct RecordingSummary {
  std::string format;  // "ROS 1 bag (lz4 chunks)", "MCAP (zstd chunks)", "rosbag2 sqlite3", "Velodyne pcap"
  std::uintmax_t bytes = 0;
  std::vector<TopicSummary> topics;
  std::vector<std::string> notes;  // anything a user should know before a run: truncation, a factory byte that lies
};

class Recording {
 public:
  virtual ~Recording() = default;
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::size_t size() const { return stamps_.size(); }
  // One per frame, seconds, never decreasing.
  const std::vector<double>& stamps() const { return stamps_; }
  // Problems that did not stop the opening (a recording cut off mid-write keeps what came before the cut).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Frame i with every attribute the recording has (ring and per-point time relative to the frame's stamp),
  // NaN/Inf and (0, 0, 0) points dropped and counted as read_scan does. Thread-safe. Throws InputError naming
  // the file, the topic and the message index (see frame_name).
  PointCloud read(std::size_t i, ScanReadReport* report = nullptr) const;
  // "FILE, topic T, message i" (or "FILE, frame i" for a pcap): how errors name a frame.
  virtual std::string frame_name(std::size_t i) const = 0;
  virtual RecordingSummary summary() const = 0;

 protected:
  explicit Recording(std::filesystem::path path) : path_(std::move(path)) {}
  // Every point of frame i; called under the recording's lock.
  virtual PointCloud read_frame(std::size_t i, ScanReadReport& report) const = 0;

  std::filesystem::path path_;
  std::vector<double> stamps_;
  std::vector<std::string> warnings_;

 private:
  mutable std::mutex mutex_;
};

// True when the path names a recording (by extension, or a rosbag2 directory) rather than a directory of scans.
bool is_recording(const std::filesystem::path& path);

// Throws InputError naming the file and the problem (missing, not a recording, no PointCloud2 topic, several
// and none chosen, an unknown topic, a corrupt index).
std::unique_ptr<Recording> open_recording(const std::filesystem::path& path, const RecordingOptions& options = {});

// Every topic with its type and counts, without choosing one; never reads point data beyond the first message.
RecordingSummary inspect_recording(const std::filesystem::path& path);

}  // namespace canyon
