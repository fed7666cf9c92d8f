#pragma once
// The PLY header: format, elements and their properties, parsed and written.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/detail/scalar_field.hpp"
#include "core/io/scan_io.hpp"

namespace canyon::io_detail {

struct PlyProperty {
  std::string name;
  ScalarType type;
  bool is_list = false;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;       // first byte after end_header
  std::size_t data_line_number = 0;  // number of the line that starts there
};

// Throws naming the file and line when the header is not PLY, names an unknown format or type, or never ends.
PlyHeader parse_ply_header(std::string_view bytes, const std::filesystem::path& file);

// The header of one vertex element with these scalar properties.
std::string format_ply_header(const std::vector<PlyProperty>& vertex_properties, std::size_t count,
                              PlyEncoding encoding);

// "float", "uchar", ...: the classic PLY spelling of a scalar type.
const char* ply_type_name(ScalarType type);

}  // namespace canyon::io_detail
