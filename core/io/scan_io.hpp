#pragma once
// Reading and writing one scan. The format follows the file extension: .pcd (ascii, binary,
// binary_compressed), .ply (ascii, binary little and big endian), .bin (KITTI: float32 x y z intensity).
//
// Fields read, of any scalar type: x y z; intensity (or scalar_intensity, i); ring (or channel, line); per-point
// time (time, t, offset_time, timestamp or time_stamp: float fields are seconds, integer fields nanoseconds);
// label; moving.
// Other fields, PCL's `_` padding and multi-element fields included, are skipped. Writers store x y z and every
// attribute present, as F4 (U2 ring, U1 label and moving), and are deterministic: identical clouds give
// identical bytes.
#include <cstddef>
#include <filesystem>
#include <string>

#include "core/types/point_cloud.hpp"

namespace canyon {

struct ScanReadReport {
  std::size_t points_in_file = 0;
  std::size_t dropped_nonfinite = 0;  // NaN or Inf in x, y or z
  std::size_t dropped_zero = 0;       // exactly (0, 0, 0): what real drivers emit for no return
  // Set when the file carries absolute per-point times (e.g. Velodyne time_stamp in seconds since the
  // epoch): the earliest such time. PointCloud::time then holds seconds from it.
  bool has_absolute_time = false;
  double absolute_time_origin = 0.0;
};

// Throws InputError naming the file and the problem (missing, truncated, bad header, field sizes that do
// not match the data, unknown extension). NaN/Inf and (0,0,0) points are dropped and counted in the report.
PointCloud read_scan(const std::filesystem::path& path, ScanReadReport* report = nullptr);

// As read_scan, and prints a one-line warning on stderr when points were dropped.
PointCloud read_scan_warn(const std::filesystem::path& path);

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };
enum class PlyEncoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

// Every attribute present in the cloud is written (covariances excepted).
void write_pcd(const std::filesystem::path& path, const PointCloud& cloud, PcdEncoding encoding);
void write_ply(const std::filesystem::path& path, const PointCloud& cloud, PlyEncoding encoding);
void write_kitti_bin(const std::filesystem::path& path, const PointCloud& cloud);
// By extension, with the default encoding of each format (binary_compressed PCD, binary little-endian PLY).
void write_scan(const std::filesystem::path& path, const PointCloud& cloud);

}  // namespace canyon
