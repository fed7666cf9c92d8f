#pragma once
// A sequence: a recording (a ROS 1 or ROS 2 bag, an MCAP file, a Velodyne pcap; see recording.hpp), or a
// directory holding one scan file per frame (directly, or under scans/ or velodyne/), sorted naturally (2 before 10), with optional times.txt (one stamp per scan, seconds),
// optional ground truth groundtruth_kitti.txt or groundtruth_tum.txt (LiDAR frame, T_world_scan at the
// scan's stamp) and an optional factors.csv (one row per frame, see the simulator).
//
// Stamps come from times.txt; else from file names that are numbers of 16 or more digits (nanoseconds)
// or contain a decimal point (seconds); else from index * period. Scans under scans/ or velodyne/ win over
// scan files in the directory itself. Stamps from file names also order the scans: 1.10 s comes before 1.5 s,
// which natural order reverses. A recording's stamps are its messages' header stamps (or record times, when
// asked) and a pcap's the capture time of each rotation's first packet.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/io/recording.hpp"
#include "core/types/trajectory.hpp"

namespace canyon {

struct Sequence {
  std::filesystem::path root;                  // the directory, or the recording
  std::vector<std::filesystem::path> scans;    // a directory's scan files; empty for a recording
  std::shared_ptr<const Recording> recording;  // null for a directory
  std::vector<double> stamps;  // one per scan, seconds
  // "times.txt", "file names (ns)", "file names (s)", "period", "message stamps" or "record times"
  std::string stamp_source;
  std::optional<Trajectory> ground_truth;
  std::optional<std::filesystem::path> factors_csv;

  std::size_t size() const { return recording ? recording->size() : scans.size(); }
  // Scan i, as read_scan or Recording::read gives it. Throws InputError naming the frame.
  PointCloud read(std::size_t i, ScanReadReport* report = nullptr) const;
  // The scan file, or "RECORDING, topic T, message i": how errors and summaries name scan i.
  std::string frame_name(std::size_t i) const;
};

// Throws InputError when the directory or recording is missing, holds no scans, or its side files are malformed
// (times.txt with a different count, unparsable ground truth, ground truth with a different count). `recording`
// applies when the path is a recording.
Sequence open_sequence(const std::filesystem::path& path, double period = 0.1,
                       const RecordingOptions& recording = {});

// Natural order of file names: digit runs compare as numbers.
bool natural_less(const std::string& a, const std::string& b);

}  // namespace canyon
