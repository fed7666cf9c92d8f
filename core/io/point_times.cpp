#include "core/io/detail/point_times.hpp"

#include <cmath>
#include <limits>

namespace canyon::io_detail {
namespace {

// Any time beyond 1e6 s (11.6 days) cannot be an offset within a scan: it is a clock reading.
constexpr double kAbsoluteSeconds = 1e6;
constexpr int64_t kAbsoluteNanoseconds = 1'000'000'000'000'000;

PointTimes from_seconds(const std::vector<double>& t) {
  PointTimes out;
  double earliest = std::numeric_limits<double>::infinity();
  for (double v : t) {
    if (!std::isfinite(v)) continue;
    if (std::abs(v) > kAbsoluteSeconds) out.absolute = true;
    if (v < earliest) earliest = v;
  }
  if (out.absolute) out.origin = earliest;
  out.seconds.resize(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) out.seconds[i] = static_cast<float>(t[i] - out.origin);
  return out;
}

// Subtracting in integers keeps nanosecond precision that a double of 1.7e18 ns would lose.
PointTimes from_nanoseconds(const std::vector<int64_t>& ns) {
  PointTimes out;
  int64_t earliest = std::numeric_limits<int64_t>::max();
  for (int64_t v : ns) {
    if (v > kAbsoluteNanoseconds || v < -kAbsoluteNanoseconds) out.absolute = true;
    if (v < earliest) earliest = v;
  }
  const int64_t origin = out.absolute ? earliest : 0;
  out.origin = static_cast<double>(origin / 1'000'000'000) + static_cast<double>(origin % 1'000'000'000) * 1e-9;
  out.seconds.resize(ns.size());
  for (std::size_t i = 0; i < ns.size(); ++i) out.seconds[i] = static_cast<float>(static_cast<double>(ns[i] - origin) * 1e-9);
  return out;
}

}  // namespace

PointTimes decode_point_times(const uint8_t* base, std::size_t stride, std::size_t n, ScalarType type, bool swap) {
  if (type.kind == ScalarKind::kFloat) {
    std::vector<double> seconds(n);
    visit_column(base, stride, n, type, swap, [&](std::size_t i, auto v) { seconds[i] = static_cast<double>(v); });
    return from_seconds(seconds);
  }
  std::vector<int64_t> nanoseconds(n);
  visit_column(base, stride, n, type, swap, [&](std::size_t i, auto v) { nanoseconds[i] = static_cast<int64_t>(v); });
  return from_nanoseconds(nanoseconds);
}

}  // namespace canyon::io_detail
