#include "core/io/detail/point_times.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace canyon::io_detail {
namespace {

// Any time beyond 1e6 s (11.6 days) cannot be an offset within a scan: it is a clock reading.
constexpr double kAbsoluteSeconds = 1e6;
constexpr int64_t kAbsoluteNanoseconds = 1'000'000'000'000'000;

}  // namespace

// Two passes over the column, finding the origin then converting, so no double copy of the times is made.
PointTimes decode_point_times(const uint8_t* base, std::size_t stride, std::size_t n, ScalarType type, bool swap) {
  PointTimes out;
  out.seconds.resize(n);
  if (type.kind == ScalarKind::kFloat) {
    double earliest = std::numeric_limits<double>::infinity();
    visit_column(base, stride, n, type, swap, [&](std::size_t, auto v) {
      const double t = static_cast<double>(v);
      if (!std::isfinite(t)) return;
      if (std::abs(t) > kAbsoluteSeconds) out.absolute = true;
      earliest = std::min(earliest, t);
    });
    if (out.absolute) out.origin = earliest;
    visit_column(base, stride, n, type, swap, [&](std::size_t i, auto v) {
      out.seconds[i] = static_cast<float>(static_cast<double>(v) - out.origin);
    });
    return out;
  }
  // Integer nanoseconds, subtracted as integers: a double of 1.7e18 ns would lose the nanoseconds.
  int64_t earliest = std::numeric_limits<int64_t>::max();
  visit_column(base, stride, n, type, swap, [&](std::size_t, auto v) {
    const auto ns = static_cast<int64_t>(v);
    if (ns > kAbsoluteNanoseconds || ns < -kAbsoluteNanoseconds) out.absolute = true;
    earliest = std::min(earliest, ns);
  });
  const int64_t origin = out.absolute ? earliest : 0;
  out.origin = static_cast<double>(origin / 1'000'000'000) + static_cast<double>(origin % 1'000'000'000) * 1e-9;
  visit_column(base, stride, n, type, swap, [&](std::size_t i, auto v) {
    out.seconds[i] = static_cast<float>(static_cast<double>(static_cast<int64_t>(v) - origin) * 1e-9);
  });
  return out;
}

}  // namespace canyon::io_detail
