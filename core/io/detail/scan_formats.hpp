#pragma once
// One reader per scan format, over the file's bytes. read_scan picks one by extension, then drops the
// unusable points; these return every point in the file.
#include <filesystem>
#include <string_view>

#include "core/io/scan_io.hpp"

namespace canyon::io_detail {

PointCloud read_pcd(const std::filesystem::path& file, std::string_view bytes, ScanReadReport& report);
PointCloud read_ply(const std::filesystem::path& file, std::string_view bytes, ScanReadReport& report);
PointCloud read_kitti_bin(const std::filesystem::path& file, std::string_view bytes, ScanReadReport& report);

}  // namespace canyon::io_detail
