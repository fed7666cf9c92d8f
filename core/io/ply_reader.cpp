#include <limits>
#include <string>

#include "core/io/detail/ascii_records.hpp"
#include "core/io/detail/cloud_assembly.hpp"
#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/ply_header.hpp"
#include "core/io/detail/scan_formats.hpp"

namespace canyon::io_detail {
namespace {

std::size_t find_vertex(const PlyHeader& h, const std::filesystem::path& file) {
  for (std::size_t e = 0; e < h.elements.size(); ++e) {
    if (h.elements[e].name == "vertex") return e;
  }
  throw_file_error(file, "no 'vertex' element in the header");
}

std::vector<FieldSpec> vertex_fields(const PlyElement& vertex, const std::filesystem::path& file) {
  std::vector<FieldSpec> fields;
  for (const auto& p : vertex.properties) {
    if (p.is_list) {
      throw_file_error(file, "vertex property '" + p.name + "' is a list; vertex properties must be scalars");
    }
    fields.push_back({p.name, p.type, 1});
  }
  return fields;
}

std::size_t record_bytes(const std::vector<FieldSpec>& fields) {
  std::size_t bytes = 0;
  for (const auto& f : fields) bytes += f.bytes();
  return bytes;
}

std::size_t checked_product(std::size_t count, std::size_t bytes, const PlyElement& e,
                            const std::filesystem::path& file) {
  if (bytes > 0 && count > std::numeric_limits<std::size_t>::max() / bytes) {
    throw_file_error(file, "element '" + e.name + "' count " + std::to_string(count) + " is too large");
  }
  return count * bytes;
}

PointCloud read_ascii(const PlyHeader& h, std::size_t v, const std::vector<FieldSpec>& fields, std::string_view bytes,
                      const std::filesystem::path& file, ScanReadReport& report) {
  TextLines lines(bytes, h.data_offset, h.data_line_number);
  std::string_view line;
  for (std::size_t e = 0; e < v; ++e) {
    for (std::size_t i = 0; i < h.elements[e].count; ++i) {
      if (!lines.next_nonblank(line)) {
        throw_file_error(file, "truncated: expected " + std::to_string(h.elements[e].count) + " '" +
                                   h.elements[e].name + "' lines before the vertices, found " + std::to_string(i));
      }
    }
  }
  const std::size_t n = h.elements[v].count;
  const AsciiRecords records = parse_ascii_records(lines, fields, n, file);
  if (v + 1 == h.elements.size() && lines.next_nonblank(line)) {
    throw_file_error(file, "line " + std::to_string(lines.line_number()) + ": more lines than the " +
                               std::to_string(n) + " vertices the header declares");
  }
  return assemble_interleaved(fields, reinterpret_cast<const uint8_t*>(records.bytes.data()), n, false, file, report);
}

PointCloud read_binary(const PlyHeader& h, std::size_t v, const std::vector<FieldSpec>& fields, std::string_view bytes,
                       const std::filesystem::path& file, ScanReadReport& report) {
  std::size_t offset = h.data_offset;
  for (std::size_t e = 0; e < v; ++e) {
    const PlyElement& before = h.elements[e];
    std::size_t size = 0;
    for (const auto& p : before.properties) {
      if (p.is_list) {
        throw_file_error(file, "element '" + before.name +
                                   "' comes before the vertices and has list properties, so the vertices cannot be "
                                   "located");
      }
      size += p.type.size;
    }
    const std::size_t skip = checked_product(before.count, size, before, file);
    if (skip > bytes.size() - offset) throw_file_error(file, "truncated inside element '" + before.name + "'");
    offset += skip;
  }
  const PlyElement& vertex = h.elements[v];
  const std::size_t required = checked_product(vertex.count, record_bytes(fields), vertex, file);
  const std::size_t found = bytes.size() - offset;
  if (found < required) {
    throw_file_error(file, "truncated: expected " + std::to_string(required) + " bytes of point data, found " +
                               std::to_string(found));
  }
  if (v + 1 == h.elements.size() && found > required) {
    throw_file_error(file, "expected " + std::to_string(required) + " bytes of point data (" +
                               std::to_string(vertex.count) + " vertices of " + std::to_string(record_bytes(fields)) +
                               " bytes), found " + std::to_string(found) +
                               ": the property types do not match the data");
  }
  const bool big_endian = h.encoding == PlyEncoding::kBinaryBigEndian;
  return assemble_interleaved(fields, reinterpret_cast<const uint8_t*>(bytes.data()) + offset, vertex.count, big_endian,
                              file, report);
}

}  // namespace

PointCloud read_ply(const std::filesystem::path& file, std::string_view bytes, ScanReadReport& report) {
  const PlyHeader h = parse_ply_header(bytes, file);
  const std::size_t v = find_vertex(h, file);
  const std::vector<FieldSpec> fields = vertex_fields(h.elements[v], file);
  if (h.encoding == PlyEncoding::kAscii) return read_ascii(h, v, fields, bytes, file, report);
  return read_binary(h, v, fields, bytes, file, report);
}

}  // namespace canyon::io_detail
