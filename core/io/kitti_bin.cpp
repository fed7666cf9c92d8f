#include <string>

#include "core/io/detail/cloud_assembly.hpp"
#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/scan_formats.hpp"
#include "core/io/detail/scratch.hpp"

namespace canyon {
namespace {

// KITTI's velodyne layout: little-endian float32 x y z intensity per point, nothing else.
constexpr std::size_t kPointBytes = 16;

}  // namespace

namespace io_detail {

PointCloud read_kitti_bin(const std::filesystem::path& file, std::string_view bytes, ScanReadReport& report) {
  if (bytes.size() % kPointBytes != 0) {
    throw_file_error(file, "size " + std::to_string(bytes.size()) +
                               " bytes is not a multiple of 16 (KITTI .bin: float32 x y z intensity per point)");
  }
  const ScalarType f4{ScalarKind::kFloat, 4};
  const std::vector<FieldSpec> fields = {{"x", f4, 1}, {"y", f4, 1}, {"z", f4, 1}, {"intensity", f4, 1}};
  return assemble_interleaved(fields, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size() / kPointBytes, false,
                              file, report);
}

}  // namespace io_detail

void write_kitti_bin(const std::filesystem::path& path, const PointCloud& cloud) {
  using namespace io_detail;
  check_consistent(cloud, "cloud written to " + path.string());
  ScratchLease output(ScratchSlot::kOutputBytes);
  std::string& out = output.bytes();
  out.resize(cloud.size() * kPointBytes);
  auto* dst = reinterpret_cast<uint8_t*>(out.data());
  for (std::size_t i = 0; i < cloud.size(); ++i, dst += kPointBytes) {
    const Vec3f& p = cloud.points[i];
    const float values[4] = {p.x, p.y, p.z, cloud.has_intensity() ? cloud.intensity[i] : 0.0f};
    for (int k = 0; k < 4; ++k) store(dst + 4 * k, values[k], kHostBigEndian);
  }
  write_file_bytes(path, out);
}

}  // namespace canyon
