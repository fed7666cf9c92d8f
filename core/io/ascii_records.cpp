#include "core/io/detail/ascii_records.hpp"

#include <algorithm>
#include <limits>
#include <type_traits>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/number_text.hpp"

namespace canyon::io_detail {
namespace {

template <typename T, typename Parsed>
bool store_parsed(std::string_view token, uint8_t* dst) {
  Parsed v;
  if (!parse_number(token, v)) return false;
  if constexpr (std::is_integral_v<T>) {
    if (v < Parsed(std::numeric_limits<T>::min()) || v > Parsed(std::numeric_limits<T>::max())) return false;
  }
  store(dst, static_cast<T>(v), kHostBigEndian);
  return true;
}

bool store_text_value(std::string_view token, ScalarType type, uint8_t* dst) {
  switch (type.kind) {
    case ScalarKind::kFloat:
      return type.size == 4 ? store_parsed<float, float>(token, dst) : store_parsed<double, double>(token, dst);
    case ScalarKind::kUnsigned:
      if (type.size == 1) return store_parsed<uint8_t, uint64_t>(token, dst);
      if (type.size == 2) return store_parsed<uint16_t, uint64_t>(token, dst);
      if (type.size == 4) return store_parsed<uint32_t, uint64_t>(token, dst);
      return store_parsed<uint64_t, uint64_t>(token, dst);
    case ScalarKind::kSigned:
      if (type.size == 1) return store_parsed<int8_t, int64_t>(token, dst);
      if (type.size == 2) return store_parsed<int16_t, int64_t>(token, dst);
      if (type.size == 4) return store_parsed<int32_t, int64_t>(token, dst);
      return store_parsed<int64_t, int64_t>(token, dst);
  }
  return false;
}

}  // namespace

AsciiRecords parse_ascii_records(TextLines& lines, const std::vector<FieldSpec>& fields, std::size_t count,
                                 const std::filesystem::path& file) {
  AsciiRecords out;
  std::size_t values_per_line = 0;
  for (const auto& f : fields) {
    out.offsets.push_back(out.record_size);
    out.record_size += f.bytes();
    values_per_line += f.count;
  }
  const std::string expected = "expected " + std::to_string(count) + " points";
  if (values_per_line == 0) throw_file_error(file, "the points have no fields");
  // Every value takes at least a character and a separator, so the text bounds the point count: the buffer is
  // sized by that bound, never by a header's count alone, and a short file fails below with the line it lacks.
  const std::size_t possible = (lines.remaining_bytes() + 1) / (2 * values_per_line);
  out.bytes.reserve(std::min(count, possible) * out.record_size);
  std::vector<std::string_view> words;
  std::string_view line;
  for (std::size_t i = 0; i < count; ++i) {
    if (!lines.next_nonblank(line)) throw_file_error(file, "truncated: " + expected + ", found " + std::to_string(i));
    split_words(line, words);
    auto where = [&] { return "line " + std::to_string(lines.line_number()) + ": "; };
    if (words.size() != values_per_line) {
      throw_file_error(file, where() + "expected " + std::to_string(values_per_line) + " values, found " +
                                 std::to_string(words.size()));
    }
    out.bytes.resize((i + 1) * out.record_size);
    auto* record = reinterpret_cast<uint8_t*>(out.bytes.data()) + i * out.record_size;
    std::size_t w = 0;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      for (std::size_t e = 0; e < fields[k].count; ++e, ++w) {
        if (!store_text_value(words[w], fields[k].type, record + out.offsets[k] + e * fields[k].type.size)) {
          throw_file_error(file, where() + "'" + std::string(words[w]) + "' is not a " + describe(fields[k].type) +
                                     " value (field '" + fields[k].name + "')");
        }
      }
    }
  }
  return out;
}

}  // namespace canyon::io_detail
