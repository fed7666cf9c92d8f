#include "tools/sim/sequence_writer.hpp"

#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::sim {
namespace {

const char* const kSideFiles[] = {"times.txt", "groundtruth_kitti.txt", "groundtruth_tum.txt", "factors.csv"};

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path.string() + ": cannot write");
  return out;
}

std::string format(const char* pattern, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, a);
  return buffer;
}

}  // namespace

SequenceWriter::SequenceWriter(const std::filesystem::path& root) : root_(root) {
  std::error_code error;
  std::filesystem::create_directories(root / "scans", error);
  if (error) throw InputError(root.string() + ": cannot create the sequence directory (" + error.message() + ")");
  // Only what this writer itself produces is removed: numbered scans and the side files.
  const std::regex numbered("[0-9]{6,}\\.pcd");
  for (const auto& entry : std::filesystem::directory_iterator(root / "scans")) {
    if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), numbered)) {
      std::filesystem::remove(entry.path());
    }
  }
  for (const char* name : kSideFiles) std::filesystem::remove(root / name, error);
}

std::filesystem::path SequenceWriter::scan_path(const std::filesystem::path& root, std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.pcd", frame);
  return root / "scans" / name;
}

void SequenceWriter::write_scan(std::size_t frame, const PointCloud& cloud) const {
  write_pcd(scan_path(root_, frame), cloud, PcdEncoding::kBinaryCompressed);
}

void SequenceWriter::write_side_files(const std::vector<FrameRecord>& frames) const {
  Trajectory truth;
  std::ofstream times = open_for_writing(root_ / "times.txt");
  std::ofstream factors = open_for_writing(root_ / "factors.csv");
  factors << "frame,stamp,motion_difference,moving_share,mask_elevation_deg\n";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const FrameRecord& f = frames[k];
    truth.push_back(f.stamp, f.pose);
    times << format("%.9f", f.stamp) << "\n";
    factors << k << "," << format("%.9f", f.stamp) << "," << format("%.9g", f.motion_difference) << ","
            << format("%.9g", f.moving_share) << "," << format("%.9g", f.mask_elevation_deg) << "\n";
  }
  if (!times || !factors) throw InputError(root_.string() + ": writing times.txt or factors.csv failed");
  write_trajectory(root_ / "groundtruth_kitti.txt", truth, TrajectoryFormat::kKitti);
  write_trajectory(root_ / "groundtruth_tum.txt", truth, TrajectoryFormat::kTum);
}

}  // namespace canyon::sim
