#include "core/io/detail/cloud_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/io/detail/field_roles.hpp"
#include "core/io/detail/point_times.hpp"

namespace canyon::io_detail {
namespace {

// Integers saturate into the target range and non-finite floats become 0, so no conversion is undefined.
template <typename Out, typename In>
Out clamp_to(In v) {
  if constexpr (std::is_floating_point_v<In>) {
    if (!std::isfinite(v)) return 0;
    const double d = std::round(static_cast<double>(v));
    return static_cast<Out>(std::clamp(d, 0.0, static_cast<double>(std::numeric_limits<Out>::max())));
  } else if constexpr (std::is_signed_v<In>) {
    if (v < 0) return 0;
    return static_cast<Out>(std::min<uint64_t>(static_cast<uint64_t>(v), std::numeric_limits<Out>::max()));
  } else {
    return static_cast<Out>(std::min<uint64_t>(v, std::numeric_limits<Out>::max()));
  }
}

template <typename Out>
std::vector<Out> decode_integer_column(const ColumnView& c, std::size_t n, ScalarType type, bool swap) {
  std::vector<Out> out(n);
  visit_column(c.base, c.stride, n, type, swap, [&](std::size_t i, auto v) { out[i] = clamp_to<Out>(v); });
  return out;
}

template <typename T>
void keep_marked(std::vector<T>& values, const std::vector<uint8_t>& keep) {
  if (values.empty()) return;
  std::size_t out = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (keep[i]) values[out++] = values[i];
  }
  values.resize(out);
}

}  // namespace

// Compacted in place: a copy would be fresh memory again (see scratch.hpp).
void drop_unusable_points(PointCloud& cloud, ScanReadReport& report) {
  std::vector<uint8_t> keep(cloud.size(), 1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3f& p = cloud.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++report.dropped_nonfinite;
      keep[i] = 0;
    } else if (p.x == 0.0f && p.y == 0.0f && p.z == 0.0f) {
      ++report.dropped_zero;
      keep[i] = 0;
    }
  }
  if (report.dropped_nonfinite + report.dropped_zero == 0) return;
  keep_marked(cloud.points, keep);
  keep_marked(cloud.intensity, keep);
  keep_marked(cloud.ring, keep);
  keep_marked(cloud.time, keep);
  keep_marked(cloud.label, keep);
  keep_marked(cloud.moving, keep);
  keep_marked(cloud.covariances, keep);
}

PointCloud assemble_cloud(const std::vector<FieldSpec>& fields, const std::vector<ColumnView>& columns, std::size_t n,
                          bool big_endian, const std::filesystem::path& file, ScanReadReport& report) {
  const std::vector<FieldRole> roles = assign_field_roles(fields, file);
  const bool swap = big_endian != kHostBigEndian;
  PointCloud cloud;
  cloud.points.resize(n);
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const ColumnView& c = columns[k];
    const ScalarType type = fields[k].type;
    switch (roles[k]) {
      case FieldRole::kIgnored: break;
      case FieldRole::kX:
        visit_column(c.base, c.stride, n, type, swap, [&](std::size_t i, auto v) { cloud.points[i].x = float(v); });
        break;
      case FieldRole::kY:
        visit_column(c.base, c.stride, n, type, swap, [&](std::size_t i, auto v) { cloud.points[i].y = float(v); });
        break;
      case FieldRole::kZ:
        visit_column(c.base, c.stride, n, type, swap, [&](std::size_t i, auto v) { cloud.points[i].z = float(v); });
        break;
      case FieldRole::kIntensity:
        cloud.intensity.resize(n);
        visit_column(c.base, c.stride, n, type, swap, [&](std::size_t i, auto v) { cloud.intensity[i] = float(v); });
        break;
      case FieldRole::kRing: cloud.ring = decode_integer_column<uint16_t>(c, n, type, swap); break;
      case FieldRole::kLabel: cloud.label = decode_integer_column<uint8_t>(c, n, type, swap); break;
      case FieldRole::kMoving: cloud.moving = decode_integer_column<uint8_t>(c, n, type, swap); break;
      case FieldRole::kTime: {
        PointTimes times = decode_point_times(c.base, c.stride, n, type, swap, file);
        cloud.time = std::move(times.seconds);
        report.has_absolute_time = times.absolute;
        report.absolute_time_origin = times.origin;
        break;
      }
    }
  }
  return cloud;
}

PointCloud assemble_interleaved(const std::vector<FieldSpec>& fields, const uint8_t* data, std::size_t n,
                                bool big_endian, const std::filesystem::path& file, ScanReadReport& report) {
  std::size_t record = 0;
  for (const auto& f : fields) record += f.bytes();
  std::vector<ColumnView> columns;
  std::size_t offset = 0;
  for (const auto& f : fields) {
    columns.push_back({data + offset, record});
    offset += f.bytes();
  }
  return assemble_cloud(fields, columns, n, big_endian, file, report);
}

}  // namespace canyon::io_detail
