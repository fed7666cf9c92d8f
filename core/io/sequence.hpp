#pragma once
// A sequence on disk: a directory holding one scan file per frame (directly, or under scans/ or
// velodyne/), sorted naturally (2 before 10), with optional times.txt (one stamp per scan, seconds),
// optional ground truth groundtruth_kitti.txt or groundtruth_tum.txt (LiDAR frame, T_world_scan at the
// scan's stamp) and an optional factors.csv (one row per frame, see the simulator).
//
// Stamps come from times.txt; else from file names that are numbers of 16 or more digits (nanoseconds)
// or contain a decimal point (seconds); else from index * period. Scans under scans/ or velodyne/ win over
// scan files in the directory itself. Stamps from file names also order the scans: 1.10 s comes before 1.5 s,
// which natural order reverses.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/types/trajectory.hpp"

namespace canyon {

struct Sequence {
  std::filesystem::path root;
  std::vector<std::filesystem::path> scans;
  std::vector<double> stamps;  // one per scan, seconds
  std::string stamp_source;    // "times.txt", "file names (ns)", "file names (s)" or "period"
  std::optional<Trajectory> ground_truth;
  std::optional<std::filesystem::path> factors_csv;
};

// Throws InputError when the directory is missing, holds no scans, or its side files are malformed
// (times.txt with a different count, unparsable ground truth, ground truth with a different count).
Sequence open_sequence(const std::filesystem::path& dir, double period = 0.1);

// Natural order of file names: digit runs compare as numbers.
bool natural_less(const std::string& a, const std::string& b);

}  // namespace canyon
