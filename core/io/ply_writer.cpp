#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/output_fields.hpp"
#include "core/io/detail/ply_header.hpp"
#include "core/io/detail/scratch.hpp"
#include "core/io/scan_io.hpp"

namespace canyon {

void write_ply(const std::filesystem::path& path, const PointCloud& cloud, PlyEncoding encoding) {
  using namespace io_detail;
  check_consistent(cloud, "cloud written to " + path.string());
  const std::vector<OutputField> fields = output_fields(cloud);
  std::vector<PlyProperty> properties;
  for (const auto& f : fields) properties.push_back({f.spec.name, f.spec.type, false});
  ScratchLease output(ScratchSlot::kOutputBytes);
  std::string& out = output.bytes();
  out.append(format_ply_header(properties, cloud.size(), encoding));  // append keeps the capacity
  if (encoding == PlyEncoding::kAscii) {
    append_text_lines(out, cloud, fields);
  } else {
    append_interleaved(out, cloud, fields, encoding == PlyEncoding::kBinaryBigEndian);
  }
  write_file_bytes(path, out);
}

}  // namespace canyon
