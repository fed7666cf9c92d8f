#include "core/io/detail/pcd_header.hpp"

#include <limits>
#include <optional>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/number_text.hpp"
#include "core/io/detail/text_lines.hpp"

namespace canyon::io_detail {
namespace {

using Words = std::vector<std::string_view>;

// PCL's largest descriptors (FPFH, VFH) have a few hundred elements; a far larger COUNT is a corrupt header, and
// bounding it keeps the point size from overflowing.
constexpr uint64_t kMaxElements = 1u << 20;

bool is_pcd_keyword(std::string_view w) {
  for (const char* k :
       {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"}) {
    if (w == k) return true;
  }
  return false;
}

struct RawHeader {
  std::optional<Words> fields, sizes, types, counts;
  std::optional<uint64_t> width, height, points;
  std::optional<std::string_view> data;
};

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::filesystem::path& file) : lines_(bytes), file_(file) {}

  // Reads lines through DATA into raw_; returns the header with the DATA position filled in.
  PcdHeader read_lines() {
    PcdHeader header;
    std::string_view line;
    Words words;
    bool first = true;
    while (lines_.next(line)) {
      split_words(line, words);
      if (words.empty() || words[0][0] == '#') continue;
      if (first && !is_pcd_keyword(words[0])) {
        throw_file_error(file_, "not a PCD file: the header starts with '" + std::string(words[0]) + "'");
      }
      first = false;
      const std::string_view key = words[0];
      const Words values(words.begin() + 1, words.end());
      if (std::optional<Words>* list = list_slot(key)) {
        set_once(*list, values, key);
      } else if (std::optional<uint64_t>* count = count_slot(key)) {
        set_once(*count, count_value(values, key), key);
      } else if (key == "DATA") {
        if (values.size() != 1) {
          fail("line " + line_no() + ": DATA takes one encoding (ascii, binary, binary_compressed)");
        }
        raw_.data = values[0];
        header.data_offset = lines_.offset();
        header.data_line_number = lines_.line_number() + 1;
        return header;
      }
    }
    if (first) throw_file_error(file_, "empty header: not a PCD file");
    fail("the header has no DATA line");
  }

  const RawHeader& raw() const { return raw_; }
  // A header whose last line ends the file without a line end was cut short: that is the problem to name,
  // whatever the cut line then fails on.
  [[noreturn]] void fail(const std::string& problem) const {
    if (lines_.ended_inside_line()) throw_file_error(file_, "truncated: the file ends inside the header (" + problem + ")");
    throw_file_error(file_, problem);
  }

 private:
  std::string line_no() const { return std::to_string(lines_.line_number()); }

  std::optional<Words>* list_slot(std::string_view key) {
    if (key == "FIELDS" || key == "COLUMNS") return &raw_.fields;
    if (key == "SIZE") return &raw_.sizes;
    if (key == "TYPE") return &raw_.types;
    if (key == "COUNT") return &raw_.counts;
    return nullptr;
  }

  std::optional<uint64_t>* count_slot(std::string_view key) {
    if (key == "WIDTH") return &raw_.width;
    if (key == "HEIGHT") return &raw_.height;
    if (key == "POINTS") return &raw_.points;
    return nullptr;
  }

  template <typename T>
  void set_once(std::optional<T>& slot, T value, std::string_view key) {
    if (slot) fail("line " + line_no() + ": " + std::string(key) + " appears twice in the header");
    slot = std::move(value);
  }

  uint64_t count_value(const Words& values, std::string_view key) const {
    uint64_t v = 0;
    if (values.size() != 1 || !parse_number(values[0], v)) {
      fail("line " + line_no() + ": " + std::string(key) + " must be one non-negative integer");
    }
    return v;
  }

  TextLines lines_;
  const std::filesystem::path& file_;
  RawHeader raw_;
};

std::optional<ScalarKind> kind_of_letter(std::string_view letter) {
  if (letter == "F") return ScalarKind::kFloat;
  if (letter == "U") return ScalarKind::kUnsigned;
  if (letter == "I") return ScalarKind::kSigned;
  return std::nullopt;
}

ScalarType parse_type(std::string_view letter, std::string_view size, const std::string& field,
                      const HeaderParser& parser) {
  uint64_t bytes = 0;
  if (!parse_number(size, bytes)) {
    parser.fail("field '" + field + "': SIZE '" + std::string(size) + "' is not a number");
  }
  const auto kind = kind_of_letter(letter);
  if (!kind) parser.fail("field '" + field + "': unknown TYPE '" + std::string(letter) + "' (expected F, U or I)");
  const ScalarType type{*kind, static_cast<std::size_t>(bytes)};
  if (bytes > 8 || !is_valid(type)) {
    parser.fail("field '" + field + "': TYPE " + std::string(letter) + " with SIZE " + std::string(size) +
                " is not supported (F takes 4 or 8, U and I take 1, 2, 4 or 8)");
  }
  return type;
}

std::vector<FieldSpec> build_fields(const RawHeader& raw, const HeaderParser& parser) {
  if (!raw.fields) parser.fail("the header has no FIELDS line");
  if (!raw.sizes) parser.fail("the header has no SIZE line");
  if (!raw.types) parser.fail("the header has no TYPE line");
  const std::size_t n = raw.fields->size();
  if (n == 0) parser.fail("FIELDS names no field");
  auto check_length = [&](const Words& list, const char* key) {
    if (list.size() != n) {
      parser.fail(std::string(key) + " has " + std::to_string(list.size()) + " entries for " + std::to_string(n) +
                  " FIELDS");
    }
  };
  check_length(*raw.sizes, "SIZE");
  check_length(*raw.types, "TYPE");
  if (raw.counts) check_length(*raw.counts, "COUNT");
  std::vector<FieldSpec> fields(n);
  for (std::size_t k = 0; k < n; ++k) {
    fields[k].name = std::string((*raw.fields)[k]);
    fields[k].type = parse_type((*raw.types)[k], (*raw.sizes)[k], fields[k].name, parser);
    if (raw.counts) {
      uint64_t count = 0;
      if (!parse_number((*raw.counts)[k], count) || count == 0 || count > kMaxElements) {
        parser.fail("field '" + fields[k].name + "': COUNT '" + std::string((*raw.counts)[k]) +
                    "' is not a positive element count");
      }
      fields[k].count = static_cast<std::size_t>(count);
    }
  }
  return fields;
}

std::size_t point_count(const RawHeader& raw, const HeaderParser& parser) {
  const uint64_t width = raw.width.value_or(0), height = raw.height.value_or(1);
  if (height != 0 && width > std::numeric_limits<uint64_t>::max() / height) parser.fail("WIDTH * HEIGHT overflows");
  const uint64_t organised = width * height;
  if (organised == 0) {
    if (!raw.points) parser.fail("the header gives no point count (WIDTH * HEIGHT is 0 and there is no POINTS line)");
    return static_cast<std::size_t>(*raw.points);
  }
  if (raw.points && *raw.points != organised) {
    parser.fail("inconsistent header: WIDTH * HEIGHT is " + std::to_string(organised) + " but POINTS is " +
                std::to_string(*raw.points));
  }
  return static_cast<std::size_t>(organised);
}

PcdEncoding parse_encoding(std::string_view data, const HeaderParser& parser) {
  if (data == "ascii") return PcdEncoding::kAscii;
  if (data == "binary") return PcdEncoding::kBinary;
  if (data == "binary_compressed") return PcdEncoding::kBinaryCompressed;
  parser.fail("unknown DATA encoding '" + std::string(data) + "' (expected ascii, binary or binary_compressed)");
}

const char* encoding_name(PcdEncoding e) {
  switch (e) {
    case PcdEncoding::kAscii: return "ascii";
    case PcdEncoding::kBinary: return "binary";
    case PcdEncoding::kBinaryCompressed: return "binary_compressed";
  }
  return "binary";
}

}  // namespace

std::size_t PcdHeader::point_bytes() const {
  std::size_t bytes = 0;
  for (const auto& f : fields) bytes += f.bytes();
  return bytes;
}

PcdHeader parse_pcd_header(std::string_view bytes, const std::filesystem::path& file) {
  HeaderParser parser(bytes, file);
  PcdHeader header = parser.read_lines();
  header.fields = build_fields(parser.raw(), parser);
  header.points = point_count(parser.raw(), parser);
  header.encoding = parse_encoding(*parser.raw().data, parser);
  return header;
}

std::string format_pcd_header(const std::vector<FieldSpec>& fields, std::size_t points, PcdEncoding encoding) {
  std::string names, sizes, types, counts;
  for (const auto& f : fields) {
    names += " " + f.name;
    sizes += " " + std::to_string(f.type.size);
    types += std::string(" ") + describe(f.type)[0];
    counts += " " + std::to_string(f.count);
  }
  const std::string n = std::to_string(points);
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + names + "\nSIZE" + sizes + "\nTYPE" +
         types + "\nCOUNT" + counts + "\nWIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " +
         encoding_name(encoding) + "\n";
}

}  // namespace canyon::io_detail
