#pragma once
// The scalar field types that PCD and PLY files share, and typed access to their bytes in either byte order.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace canyon::io_detail {

enum class ScalarKind : uint8_t { kFloat, kUnsigned, kSigned };

struct ScalarType {
  ScalarKind kind = ScalarKind::kFloat;
  std::size_t size = 4;  // bytes: 1, 2, 4 or 8 for integers, 4 or 8 for floats
};

struct FieldSpec {
  std::string name;
  ScalarType type;
  std::size_t count = 1;  // elements per point; fields with several (PCL's `_` padding) are skipped whole
  std::size_t bytes() const { return type.size * count; }
};

inline bool is_valid(ScalarType t) {
  const bool integer_size = t.size == 1 || t.size == 2 || t.size == 4 || t.size == 8;
  return t.kind == ScalarKind::kFloat ? (t.size == 4 || t.size == 8) : integer_size;
}

// "F4", "U2", "I1": the PCD spelling, used in messages for every format.
std::string describe(ScalarType t);

constexpr bool kHostBigEndian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

template <typename T>
T byteswapped(T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  std::reverse(b, b + sizeof(T));
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <typename T, bool Swap>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if constexpr (Swap) v = byteswapped(v);
  return v;
}

template <typename T>
void store(uint8_t* p, T v, bool swap) {
  if (swap) v = byteswapped(v);
  std::memcpy(p, &v, sizeof(T));
}

template <typename T, typename Sink>
void visit_typed_column(const uint8_t* base, std::size_t stride, std::size_t n, bool swap, Sink& sink) {
  if (swap) {
    for (std::size_t i = 0; i < n; ++i) sink(i, load<T, true>(base + i * stride));
  } else {
    for (std::size_t i = 0; i < n; ++i) sink(i, load<T, false>(base + i * stride));
  }
}

// Calls sink(i, value) for i in [0, n), the value in the field's own C++ type, read from base + i * stride.
// The type switch happens once per column, not per value.
template <typename Sink>
void visit_column(const uint8_t* base, std::size_t stride, std::size_t n, ScalarType type, bool swap, Sink&& sink) {
  switch (type.kind) {
    case ScalarKind::kFloat:
      if (type.size == 4) return visit_typed_column<float>(base, stride, n, swap, sink);
      return visit_typed_column<double>(base, stride, n, swap, sink);
    case ScalarKind::kUnsigned:
      if (type.size == 1) return visit_typed_column<uint8_t>(base, stride, n, swap, sink);
      if (type.size == 2) return visit_typed_column<uint16_t>(base, stride, n, swap, sink);
      if (type.size == 4) return visit_typed_column<uint32_t>(base, stride, n, swap, sink);
      return visit_typed_column<uint64_t>(base, stride, n, swap, sink);
    case ScalarKind::kSigned:
      if (type.size == 1) return visit_typed_column<int8_t>(base, stride, n, swap, sink);
      if (type.size == 2) return visit_typed_column<int16_t>(base, stride, n, swap, sink);
      if (type.size == 4) return visit_typed_column<int32_t>(base, stride, n, swap, sink);
      return visit_typed_column<int64_t>(base, stride, n, swap, sink);
  }
}

}  // namespace canyon::io_detail
