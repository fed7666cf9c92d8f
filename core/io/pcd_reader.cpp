#include <lzf.h>

#include <cstdint>
#include <limits>
#include <string>

#include "core/io/detail/ascii_records.hpp"
#include "core/io/detail/cloud_assembly.hpp"
#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/pcd_header.hpp"
#include "core/io/detail/scan_formats.hpp"
#include "core/io/detail/scratch.hpp"

namespace canyon::io_detail {
namespace {

// PCD binary data is little-endian (PCL writes host order, and every host it runs on is little-endian).
constexpr bool kPcdBigEndian = false;
constexpr std::size_t kLzfMaxRatio = 88;

// PCL's binary_compressed: u32 compressed size, u32 uncompressed size, then an LZF stream of the fields stored
// one after another (all points' x, then all points' y, ...). PCL pads the file after the stream with zeros.
void decompress_fields(const PcdHeader& h, std::string_view data, std::size_t required,
                       const std::filesystem::path& file, std::string& fields) {
  if (data.size() < 8) {
    throw_file_error(file,
                     "truncated: expected 8 bytes of binary_compressed sizes, found " + std::to_string(data.size()));
  }
  const auto* words = reinterpret_cast<const uint8_t*>(data.data());
  const std::size_t compressed = load<uint32_t, kHostBigEndian>(words);
  const std::size_t uncompressed = load<uint32_t, kHostBigEndian>(words + 4);
  if (uncompressed != required) {
    throw_file_error(file, "binary_compressed data decompresses to " + std::to_string(uncompressed) +
                               " bytes, but the header's fields need " + std::to_string(required) + " (" +
                               std::to_string(h.points) + " points of " + std::to_string(h.point_bytes()) +
                               " bytes): the field sizes do not match the data");
  }
  if (compressed > data.size() - 8) {
    throw_file_error(file, "truncated: expected " + std::to_string(compressed) +
                               " bytes of compressed point data, found " + std::to_string(data.size() - 8));
  }
  // An LZF back-reference of 3 bytes yields at most 264, so a larger ratio is a corrupt size word, caught
  // before allocating for it.
  if (uncompressed / kLzfMaxRatio > compressed) {
    throw_file_error(file, "corrupt LZF stream: " + std::to_string(compressed) + " compressed bytes cannot hold " +
                               std::to_string(uncompressed));
  }
  fields.resize(uncompressed);
  if (uncompressed == 0) return;
  const unsigned decoded = lzf_decompress(data.data() + 8, static_cast<unsigned>(compressed), fields.data(),
                                          static_cast<unsigned>(uncompressed));
  if (decoded != uncompressed) {
    throw_file_error(file, "corrupt LZF stream in the binary_compressed data (decoded " + std::to_string(decoded) +
                               " of " + std::to_string(uncompressed) + " bytes)");
  }
}

PointCloud assemble_field_major(const PcdHeader& h, const std::string& fields, const std::filesystem::path& file,
                                ScanReadReport& report) {
  std::vector<ColumnView> columns;
  std::size_t offset = 0;
  const auto* base = reinterpret_cast<const uint8_t*>(fields.data());
  for (const auto& f : h.fields) {
    columns.push_back({base + offset, f.bytes()});
    offset += f.bytes() * h.points;
  }
  return assemble_cloud(h.fields, columns, h.points, kPcdBigEndian, file, report);
}

}  // namespace

PointCloud read_pcd(const std::filesystem::path& file, std::string_view bytes, ScanReadReport& report) {
  const PcdHeader h = parse_pcd_header(bytes, file);
  if (h.points > std::numeric_limits<std::size_t>::max() / h.point_bytes()) {
    throw_file_error(file, "POINTS " + std::to_string(h.points) + " is too large");
  }
  const std::size_t required = h.points * h.point_bytes();
  const std::string_view data = bytes.substr(h.data_offset);
  switch (h.encoding) {
    case PcdEncoding::kAscii: {
      TextLines lines(bytes, h.data_offset, h.data_line_number);
      const AsciiRecords records = parse_ascii_records(lines, h.fields, h.points, file);
      std::string_view extra;
      if (lines.next_nonblank(extra)) {
        throw_file_error(file, "line " + std::to_string(lines.line_number()) + ": more data lines than the " +
                                   std::to_string(h.points) + " points the header declares");
      }
      return assemble_interleaved(h.fields, reinterpret_cast<const uint8_t*>(records.bytes.data()), h.points,
                                  kPcdBigEndian, file, report);
    }
    case PcdEncoding::kBinary:
      if (data.size() < required) {
        throw_file_error(file, "truncated: expected " + std::to_string(required) + " bytes of point data, found " +
                                   std::to_string(data.size()));
      }
      if (data.size() > required) {
        throw_file_error(file, "expected " + std::to_string(required) + " bytes of point data (" +
                                   std::to_string(h.points) + " points of " + std::to_string(h.point_bytes()) +
                                   " bytes), found " + std::to_string(data.size()) +
                                   ": the field sizes do not match the data");
      }
      return assemble_interleaved(h.fields, reinterpret_cast<const uint8_t*>(data.data()), h.points, kPcdBigEndian,
                                  file, report);
    case PcdEncoding::kBinaryCompressed: {
      ScratchLease lease(ScratchSlot::kFieldBytes);
      decompress_fields(h, data, required, file, lease.bytes());
      return assemble_field_major(h, lease.bytes(), file, report);
    }
  }
  throw_file_error(file, "unknown PCD encoding");
}

}  // namespace canyon::io_detail
