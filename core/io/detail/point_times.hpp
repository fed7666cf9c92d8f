#pragma once
// Per-point times as seconds. Files store them as float seconds (relative, or absolute since the epoch) or as
// integer nanoseconds (Ouster's `t`, Livox's `offset_time`); canyon keeps float seconds from the earliest point
// when they are absolute, which a float cannot hold to microseconds.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/io/detail/scalar_field.hpp"

namespace canyon::io_detail {

struct PointTimes {
  std::vector<float> seconds;  // relative to `origin` when absolute
  bool absolute = false;
  double origin = 0.0;  // seconds; the earliest time in the file when absolute
};

// Reads the time field's column (see visit_column) and converts it. Throws InputError naming `file` when the
// times span more than any scan can last (1e6 s): such a field is corrupt.
PointTimes decode_point_times(const uint8_t* base, std::size_t stride, std::size_t n, ScalarType type, bool swap,
                              const std::filesystem::path& file);

}  // namespace canyon::io_detail
