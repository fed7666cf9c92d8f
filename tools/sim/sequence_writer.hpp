#pragma once
// Writes a simulated drive in the spine's sequence layout (core/io/sequence.hpp): scans/000000.pcd ...
// (binary_compressed PCD with x y z intensity ring time label moving), times.txt, groundtruth_kitti.txt
// and groundtruth_tum.txt (LiDAR frame, T_world_scan at each scan's stamp) and factors.csv. Every number
// is printed in a fixed format, and nothing else (no timings, versions or paths) goes into the files.
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "core/types/point_cloud.hpp"

namespace canyon::sim {

struct FrameRecord {
  double stamp = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // T_world_scan
  double motion_difference = 0.0;  // from this frame to the next (the pose one sweep later for the last)
  double moving_share = 0.0;
  double mask_elevation_deg = 0.0;
};

class SequenceWriter {
 public:
  // Creates root/scans; scans and side files a previous run left there are removed first.
  explicit SequenceWriter(const std::filesystem::path& root);

  static std::filesystem::path scan_path(const std::filesystem::path& root, std::size_t frame);
  void write_scan(std::size_t frame, const PointCloud& cloud) const;
  // times.txt, the two ground truths and factors.csv, one line (row) per frame.
  void write_side_files(const std::vector<FrameRecord>& frames) const;

 private:
  std::filesystem::path root_;
};

}  // namespace canyon::sim
