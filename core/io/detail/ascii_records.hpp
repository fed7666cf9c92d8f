#pragma once
// ASCII point data (PCD ascii, PLY ascii) parsed into packed little-endian records, the layout of binary PCD,
// so every encoding decodes through the same column path.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/detail/scalar_field.hpp"
#include "core/io/detail/text_lines.hpp"

namespace canyon::io_detail {

struct AsciiRecords {
  std::string bytes;                 // count records of record_size bytes
  std::size_t record_size = 0;       // sum of the fields' bytes()
  std::vector<std::size_t> offsets;  // of each field inside a record
};

// Reads `count` non-blank lines from `lines`, each holding one value per field element. Throws naming the file
// and line when a line has the wrong number of values, a value does not fit its field type, or lines run out.
AsciiRecords parse_ascii_records(TextLines& lines, const std::vector<FieldSpec>& fields, std::size_t count,
                                 const std::filesystem::path& file);

}  // namespace canyon::io_detail
