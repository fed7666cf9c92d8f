#include "core/io/detail/point_times.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/io/detail/file_bytes.hpp"

namespace canyon::io_detail {
namespace {

// Any time beyond 1e6 s (11.6 days) cannot be an offset within a scan: it is a clock reading. Likewise no
// scan lasts that long, so times spread wider than that are corrupt.
constexpr double kAbsoluteSeconds = 1e6;
constexpr uint64_t kAbsoluteNanoseconds = 1'000'000'000'000'000;
constexpr uint64_t kNanosecondsPerSecond = 1'000'000'000;

// An integer time as an unsigned key that orders as the value does (int64 shifted up by 2^63), so the
// difference of two keys is the exact span however far apart the values are.
template <typename T>
uint64_t order_key(T v) {
  if constexpr (std::is_signed_v<T>) return static_cast<uint64_t>(static_cast<int64_t>(v)) ^ (uint64_t(1) << 63);
  return static_cast<uint64_t>(v);
}

template <typename T>
bool is_clock_reading(T v) {
  // Compared as doubles for floating-point fields: 1e15 is exact there, not rounded to float's 999999986991104.
  if constexpr (std::is_floating_point_v<T>) return std::abs(double(v)) > double(kAbsoluteNanoseconds);
  if constexpr (std::is_signed_v<T>) return v > int64_t(kAbsoluteNanoseconds) || v < -int64_t(kAbsoluteNanoseconds);
  return v > kAbsoluteNanoseconds;
}

// Seconds and nanoseconds converted apart: a double of 1.7e18 ns would lose the nanoseconds.
template <typename T>
double seconds_of(T ns) {
  using Wide = std::conditional_t<std::is_signed_v<T>, int64_t, uint64_t>;
  const Wide v = ns;
  return static_cast<double>(v / Wide(kNanosecondsPerSecond)) +
         static_cast<double>(v % Wide(kNanosecondsPerSecond)) * 1e-9;
}

[[noreturn]] void reject_span(const std::filesystem::path& file, double span_seconds) {
  std::ostringstream s;
  s << "per-point times span " << span_seconds << " s, more than the " << kAbsoluteSeconds
    << " s any scan can last (a corrupt time field?)";
  throw_file_error(file, s.str());
}

}  // namespace

// Two passes over the column, finding the origin then converting, so no double copy of the times is made.
PointTimes decode_point_times(const uint8_t* base, std::size_t stride, std::size_t n, ScalarType type, bool swap,
                              const std::filesystem::path& file) {
  PointTimes out;
  out.seconds.resize(n);
  if (type.kind == ScalarKind::kFloat) {
    double earliest = std::numeric_limits<double>::infinity();
    double latest = -std::numeric_limits<double>::infinity();
    visit_column(base, stride, n, type, swap, [&](std::size_t, auto v) {
      const double t = static_cast<double>(v);
      if (!std::isfinite(t)) return;
      if (std::abs(t) > kAbsoluteSeconds) out.absolute = true;
      earliest = std::min(earliest, t);
      latest = std::max(latest, t);
    });
    if (latest - earliest > kAbsoluteSeconds) reject_span(file, latest - earliest);
    if (out.absolute) out.origin = earliest;
    visit_column(base, stride, n, type, swap, [&](std::size_t i, auto v) {
      out.seconds[i] = static_cast<float>(static_cast<double>(v) - out.origin);
    });
    return out;
  }
  // Integer nanoseconds. Spans are taken between order keys, in unsigned arithmetic, which cannot overflow.
  uint64_t earliest = std::numeric_limits<uint64_t>::max(), latest = 0;
  visit_column(base, stride, n, type, swap, [&](std::size_t, auto v) {
    if (is_clock_reading(v)) out.absolute = true;
    const uint64_t key = order_key(v);
    if (key < earliest) out.origin = seconds_of(v);
    earliest = std::min(earliest, key);
    latest = std::max(latest, key);
  });
  const uint64_t span = n > 0 ? latest - earliest : 0;
  if (span > kAbsoluteNanoseconds) reject_span(file, static_cast<double>(span) * 1e-9);
  if (!out.absolute) out.origin = 0.0;
  visit_column(base, stride, n, type, swap, [&](std::size_t i, auto v) {
    // Relative times lie within +-1e15 ns, where a double is exact.
    const double ns = out.absolute ? static_cast<double>(order_key(v) - earliest) : static_cast<double>(v);
    out.seconds[i] = static_cast<float>(ns * 1e-9);
  });
  return out;
}

}  // namespace canyon::io_detail
