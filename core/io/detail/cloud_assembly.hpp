#pragma once
// Turns decoded field columns into a PointCloud. Every encoding (PCD ascii, binary, binary_compressed; PLY;
// KITTI .bin) ends here, so the field mapping and conversions are written once.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/io/detail/scalar_field.hpp"
#include "core/io/scan_io.hpp"

namespace canyon::io_detail {

// Where one field's values lie: point i's first element at base + i * stride.
struct ColumnView {
  const uint8_t* base = nullptr;
  std::size_t stride = 0;
};

// All n points of the file (nothing dropped yet). Sets report.has_absolute_time and absolute_time_origin.
PointCloud assemble_cloud(const std::vector<FieldSpec>& fields, const std::vector<ColumnView>& columns, std::size_t n,
                          bool big_endian, const std::filesystem::path& file, ScanReadReport& report);

// The common layout: point after point, each point's fields side by side (binary PCD and PLY, parsed ASCII).
PointCloud assemble_interleaved(const std::vector<FieldSpec>& fields, const uint8_t* data, std::size_t n,
                                bool big_endian, const std::filesystem::path& file, ScanReadReport& report);

// Registration cannot use points without a position, and (0, 0, 0) is what drivers emit for "no return":
// both are dropped, every attribute with them, and counted in the report.
void drop_unusable_points(PointCloud& cloud, ScanReadReport& report);

}  // namespace canyon::io_detail
