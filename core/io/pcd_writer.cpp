#include <lzf.h>

#include <cstdint>
#include <limits>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/output_fields.hpp"
#include "core/io/detail/pcd_header.hpp"
#include "core/io/detail/scratch.hpp"
#include "core/io/scan_io.hpp"

namespace canyon {
namespace {

using namespace io_detail;

// PCL's layout: u32 compressed size, u32 uncompressed size, then the LZF stream of the field-major data. The
// stream is compressed straight into `out` after the header, so the frame is copied once.
void append_compressed(std::string& out, const std::string& fields, const std::filesystem::path& path) {
  if (fields.size() > std::numeric_limits<uint32_t>::max()) {
    throw_file_error(path, "cloud too large for binary_compressed PCD (" + std::to_string(fields.size()) + " bytes)");
  }
  // LZF expands incompressible input by at most one byte in 32.
  const std::size_t bound = fields.size() + fields.size() / 32 + 64;
  const std::size_t start = out.size();
  out.resize(start + 8 + bound);
  auto* sizes = reinterpret_cast<uint8_t*>(out.data()) + start;
  unsigned compressed = 0;
  if (!fields.empty()) {
    compressed = lzf_compress(fields.data(), static_cast<unsigned>(fields.size()), out.data() + start + 8,
                              static_cast<unsigned>(bound));
    if (compressed == 0) throw_file_error(path, "LZF compression failed");
  }
  store(sizes, static_cast<uint32_t>(compressed), kHostBigEndian);
  store(sizes + 4, static_cast<uint32_t>(fields.size()), kHostBigEndian);
  out.resize(start + 8 + compressed);
}

}  // namespace

void write_pcd(const std::filesystem::path& path, const PointCloud& cloud, PcdEncoding encoding) {
  check_consistent(cloud, "cloud written to " + path.string());
  const std::vector<OutputField> fields = output_fields(cloud);
  ScratchLease output(ScratchSlot::kOutputBytes);
  std::string& out = output.bytes();
  out.append(format_pcd_header(specs_of(fields), cloud.size(), encoding));  // append keeps the capacity
  switch (encoding) {
    case PcdEncoding::kAscii: append_text_lines(out, cloud, fields); break;
    case PcdEncoding::kBinary: append_interleaved(out, cloud, fields, false); break;
    case PcdEncoding::kBinaryCompressed: {
      ScratchLease field_major(ScratchSlot::kFieldBytes);
      append_field_major(field_major.bytes(), cloud, fields);
      append_compressed(out, field_major.bytes(), path);
      break;
    }
  }
  write_file_bytes(path, out);
}

}  // namespace canyon
