#pragma once
// The PCD header (PCL's format, v0.7): parsed and checked for consistency, and written.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/detail/scalar_field.hpp"
#include "core/io/scan_io.hpp"

namespace canyon::io_detail {

struct PcdHeader {
  std::vector<FieldSpec> fields;
  std::size_t points = 0;
  PcdEncoding encoding = PcdEncoding::kBinary;
  std::size_t data_offset = 0;       // first byte after the DATA line
  std::size_t data_line_number = 0;  // number of the line that starts there
  std::size_t point_bytes() const;
};

// Throws naming the file when the header is not PCD, lacks FIELDS/SIZE/TYPE/DATA, has SIZE/TYPE/COUNT lists
// whose length differs from FIELDS, an unsupported type, an unknown DATA encoding, or WIDTH * HEIGHT != POINTS.
// WIDTH * HEIGHT = 0 (old drivers write WIDTH 0) falls back to POINTS.
PcdHeader parse_pcd_header(std::string_view bytes, const std::filesystem::path& file);

// The header PCL writes, through the DATA line: unorganised (HEIGHT 1), identity viewpoint.
std::string format_pcd_header(const std::vector<FieldSpec>& fields, std::size_t points, PcdEncoding encoding);

}  // namespace canyon::io_detail
