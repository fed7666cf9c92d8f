#include "core/io/scan_io.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/io/detail/cloud_assembly.hpp"
#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/scan_formats.hpp"
#include "core/io/detail/scratch.hpp"

namespace canyon {
namespace {

using io_detail::throw_file_error;

enum class ScanFormat { kPcd, kPly, kKittiBin };

ScanFormat format_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".pcd") return ScanFormat::kPcd;
  if (ext == ".ply") return ScanFormat::kPly;
  if (ext == ".bin") return ScanFormat::kKittiBin;
  throw_file_error(path, "unknown scan extension '" + path.extension().string() + "' (expected .pcd, .ply or .bin)");
}

}  // namespace

PointCloud read_scan(const std::filesystem::path& path, ScanReadReport* report) {
  const ScanFormat format = format_of(path);
  io_detail::ScratchLease lease(io_detail::ScratchSlot::kFileBytes);
  std::string& bytes = lease.bytes();
  io_detail::read_file_bytes(path, bytes);
  if (bytes.empty()) throw_file_error(path, "empty file");
  ScanReadReport local;
  PointCloud cloud;
  switch (format) {
    case ScanFormat::kPcd: cloud = io_detail::read_pcd(path, bytes, local); break;
    case ScanFormat::kPly: cloud = io_detail::read_ply(path, bytes, local); break;
    case ScanFormat::kKittiBin: cloud = io_detail::read_kitti_bin(path, bytes, local); break;
  }
  local.points_in_file = cloud.size();
  io_detail::drop_unusable_points(cloud, local);
  if (report != nullptr) *report = local;
  return cloud;
}

PointCloud read_scan_warn(const std::filesystem::path& path) {
  ScanReadReport report;
  PointCloud cloud = read_scan(path, &report);
  const std::size_t dropped = report.dropped_nonfinite + report.dropped_zero;
  if (dropped > 0) {
    std::fprintf(stderr, "canyon: warning: %s: dropped %zu of %zu points (%zu NaN/Inf, %zu at (0,0,0))\n",
                 path.string().c_str(), dropped, report.points_in_file, report.dropped_nonfinite, report.dropped_zero);
  }
  return cloud;
}

void write_scan(const std::filesystem::path& path, const PointCloud& cloud) {
  switch (format_of(path)) {
    case ScanFormat::kPcd: return write_pcd(path, cloud, PcdEncoding::kBinaryCompressed);
    case ScanFormat::kPly: return write_ply(path, cloud, PlyEncoding::kBinaryLittleEndian);
    case ScanFormat::kKittiBin: return write_kitti_bin(path, cloud);
  }
}

}  // namespace canyon
