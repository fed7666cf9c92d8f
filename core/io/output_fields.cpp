#include "core/io/detail/output_fields.hpp"

#include "core/io/detail/number_text.hpp"

namespace canyon::io_detail {
namespace {

constexpr ScalarType kF4{ScalarKind::kFloat, 4};
constexpr ScalarType kU2{ScalarKind::kUnsigned, 2};
constexpr ScalarType kU1{ScalarKind::kUnsigned, 1};

template <typename Get>
void store_each(std::size_t n, uint8_t* dst, std::size_t stride, bool swap, Get get) {
  for (std::size_t i = 0; i < n; ++i) store(dst + i * stride, get(i), swap);
}

// Field `role` of every point at dst + i * stride.
void store_column(const PointCloud& c, FieldRole role, uint8_t* dst, std::size_t stride, bool big_endian) {
  const bool swap = big_endian != kHostBigEndian;
  const std::size_t n = c.size();
  switch (role) {
    case FieldRole::kX: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.points[i].x; });
    case FieldRole::kY: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.points[i].y; });
    case FieldRole::kZ: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.points[i].z; });
    case FieldRole::kIntensity: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.intensity[i]; });
    case FieldRole::kRing: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.ring[i]; });
    case FieldRole::kTime: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.time[i]; });
    case FieldRole::kLabel: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.label[i]; });
    case FieldRole::kMoving: return store_each(n, dst, stride, swap, [&](std::size_t i) { return c.moving[i]; });
    case FieldRole::kIgnored: return;
  }
}

void append_value_text(std::string& out, const PointCloud& c, FieldRole role, std::size_t i) {
  switch (role) {
    case FieldRole::kX: return append_number(out, c.points[i].x);
    case FieldRole::kY: return append_number(out, c.points[i].y);
    case FieldRole::kZ: return append_number(out, c.points[i].z);
    case FieldRole::kIntensity: return append_number(out, c.intensity[i]);
    case FieldRole::kRing: return append_number(out, uint64_t{c.ring[i]});
    case FieldRole::kTime: return append_number(out, c.time[i]);
    case FieldRole::kLabel: return append_number(out, uint64_t{c.label[i]});
    case FieldRole::kMoving: return append_number(out, uint64_t{c.moving[i]});
    case FieldRole::kIgnored: return;
  }
}

uint8_t* grow(std::string& out, std::size_t bytes) {
  const std::size_t start = out.size();
  out.resize(start + bytes);
  return reinterpret_cast<uint8_t*>(out.data()) + start;
}

}  // namespace

std::vector<OutputField> output_fields(const PointCloud& cloud) {
  std::vector<OutputField> fields = {
      {FieldRole::kX, {"x", kF4, 1}}, {FieldRole::kY, {"y", kF4, 1}}, {FieldRole::kZ, {"z", kF4, 1}}};
  if (cloud.has_intensity()) fields.push_back({FieldRole::kIntensity, {"intensity", kF4, 1}});
  if (cloud.has_ring()) fields.push_back({FieldRole::kRing, {"ring", kU2, 1}});
  if (cloud.has_time()) fields.push_back({FieldRole::kTime, {"time", kF4, 1}});
  if (cloud.has_label()) fields.push_back({FieldRole::kLabel, {"label", kU1, 1}});
  if (cloud.has_moving()) fields.push_back({FieldRole::kMoving, {"moving", kU1, 1}});
  return fields;
}

std::vector<FieldSpec> specs_of(const std::vector<OutputField>& fields) {
  std::vector<FieldSpec> specs;
  for (const auto& f : fields) specs.push_back(f.spec);
  return specs;
}

std::size_t record_bytes(const std::vector<OutputField>& fields) {
  std::size_t bytes = 0;
  for (const auto& f : fields) bytes += f.spec.bytes();
  return bytes;
}

void append_interleaved(std::string& out, const PointCloud& cloud, const std::vector<OutputField>& fields,
                        bool big_endian) {
  const std::size_t stride = record_bytes(fields);
  uint8_t* dst = grow(out, stride * cloud.size());
  for (const auto& f : fields) {
    store_column(cloud, f.role, dst, stride, big_endian);
    dst += f.spec.bytes();
  }
}

void append_field_major(std::string& out, const PointCloud& cloud, const std::vector<OutputField>& fields) {
  uint8_t* dst = grow(out, record_bytes(fields) * cloud.size());
  for (const auto& f : fields) {
    store_column(cloud, f.role, dst, f.spec.bytes(), false);
    dst += f.spec.bytes() * cloud.size();
  }
}

void append_text_lines(std::string& out, const PointCloud& cloud, const std::vector<OutputField>& fields) {
  out.reserve(out.size() + cloud.size() * fields.size() * 10);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (k > 0) out += ' ';
      append_value_text(out, cloud, fields[k].role, i);
    }
    out += '\n';
  }
}

}  // namespace canyon::io_detail
