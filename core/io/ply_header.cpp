#include "core/io/detail/ply_header.hpp"

#include <optional>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/number_text.hpp"
#include "core/io/detail/text_lines.hpp"

namespace canyon::io_detail {
namespace {

struct TypeName {
  const char* classic;
  const char* sized;
  ScalarType type;
};

constexpr TypeName kTypeNames[] = {
    {"char", "int8", {ScalarKind::kSigned, 1}},    {"uchar", "uint8", {ScalarKind::kUnsigned, 1}},
    {"short", "int16", {ScalarKind::kSigned, 2}},  {"ushort", "uint16", {ScalarKind::kUnsigned, 2}},
    {"int", "int32", {ScalarKind::kSigned, 4}},    {"uint", "uint32", {ScalarKind::kUnsigned, 4}},
    {"float", "float32", {ScalarKind::kFloat, 4}}, {"double", "float64", {ScalarKind::kFloat, 8}},
};

std::optional<ScalarType> parse_type(std::string_view name) {
  for (const auto& t : kTypeNames) {
    if (name == t.classic || name == t.sized) return t.type;
  }
  return std::nullopt;
}

constexpr const char* kKnownFormats = " (expected ascii, binary_little_endian or binary_big_endian)";

std::optional<PlyEncoding> encoding_of(std::string_view name) {
  if (name == "ascii") return PlyEncoding::kAscii;
  if (name == "binary_little_endian") return PlyEncoding::kBinaryLittleEndian;
  if (name == "binary_big_endian") return PlyEncoding::kBinaryBigEndian;
  return std::nullopt;
}

const char* encoding_name(PlyEncoding e) {
  switch (e) {
    case PlyEncoding::kAscii: return "ascii";
    case PlyEncoding::kBinaryLittleEndian: return "binary_little_endian";
    case PlyEncoding::kBinaryBigEndian: return "binary_big_endian";
  }
  return "binary_little_endian";
}

// A header line that ends the file without a line end was cut short: that is the problem to name first.
[[noreturn]] void fail_at(const std::filesystem::path& file, const TextLines& lines, const std::string& problem) {
  const std::string at = "line " + std::to_string(lines.line_number()) + ": " + problem;
  if (lines.ended_inside_line()) throw_file_error(file, "truncated: the file ends inside the header (" + at + ")");
  throw_file_error(file, at);
}

}  // namespace

const char* ply_type_name(ScalarType type) {
  for (const auto& t : kTypeNames) {
    if (t.type.kind == type.kind && t.type.size == type.size) return t.classic;
  }
  return "double";
}

PlyHeader parse_ply_header(std::string_view bytes, const std::filesystem::path& file) {
  TextLines lines(bytes);
  std::string_view line;
  if (!lines.next(line) || line != "ply") throw_file_error(file, "not a PLY file: it does not start with 'ply'");
  PlyHeader header;
  bool have_format = false;
  std::vector<std::string_view> w;
  while (lines.next(line)) {
    split_words(line, w);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (!have_format) throw_file_error(file, "the header has no format line");
      header.data_offset = lines.offset();
      header.data_line_number = lines.line_number() + 1;
      return header;
    }
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0") fail_at(file, lines, "expected 'format <encoding> 1.0'");
      const auto encoding = encoding_of(w[1]);
      if (!encoding) fail_at(file, lines, "unknown format '" + std::string(w[1]) + "'" + kKnownFormats);
      header.encoding = *encoding;
      have_format = true;
    } else if (w[0] == "element") {
      uint64_t count = 0;
      if (w.size() != 3 || !parse_number(w[2], count)) fail_at(file, lines, "expected 'element <name> <count>'");
      header.elements.push_back({std::string(w[1]), static_cast<std::size_t>(count), {}});
    } else if (w[0] == "property") {
      if (header.elements.empty()) fail_at(file, lines, "property before any element");
      PlyProperty p;
      const bool is_list = w.size() >= 2 && w[1] == "list";
      if (w.size() != (is_list ? 5u : 3u)) {
        fail_at(file, lines, "expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      for (std::size_t k = 1; k + 1 < w.size(); ++k) {
        if (w[k] != "list" && !parse_type(w[k])) fail_at(file, lines, "unknown property type '" + std::string(w[k]) + "'");
      }
      const auto type = parse_type(is_list ? w[3] : w[1]);
      p.name = std::string(w.back());
      p.type = *type;
      p.is_list = is_list;
      header.elements.back().properties.push_back(std::move(p));
    } else {
      fail_at(file, lines, "unknown header keyword '" + std::string(w[0]) + "'");
    }
  }
  throw_file_error(file, "the header has no end_header line");
}

std::string format_ply_header(const std::vector<PlyProperty>& vertex_properties, std::size_t count,
                              PlyEncoding encoding) {
  std::string out =
      std::string("ply\nformat ") + encoding_name(encoding) + " 1.0\nelement vertex " + std::to_string(count) + "\n";
  for (const auto& p : vertex_properties) out += std::string("property ") + ply_type_name(p.type) + " " + p.name + "\n";
  return out + "end_header\n";
}

}  // namespace canyon::io_detail
