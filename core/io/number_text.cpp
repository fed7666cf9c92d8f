#include "core/io/detail/number_text.hpp"

#include <charconv>

namespace canyon::io_detail {
namespace {

template <typename T>
bool parse_whole(std::string_view token, T& out) {
  // from_chars rejects a leading '+', which some writers emit.
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && !token.empty();
}

template <typename T, typename... Format>
void append_chars(std::string& out, T v, Format... format) {
  char buffer[400];  // the longest fixed double is 309 integer digits and 17 fraction digits
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v, format...);
  out.append(buffer, ec == std::errc() ? ptr : buffer);
}

}  // namespace

bool parse_number(std::string_view token, float& out) { return parse_whole(token, out); }
bool parse_number(std::string_view token, double& out) { return parse_whole(token, out); }
bool parse_number(std::string_view token, int64_t& out) { return parse_whole(token, out); }
bool parse_number(std::string_view token, uint64_t& out) { return parse_whole(token, out); }

void append_number(std::string& out, float v) { append_chars(out, v); }
void append_number(std::string& out, double v) { append_chars(out, v); }
void append_number(std::string& out, int64_t v) { append_chars(out, v); }
void append_number(std::string& out, uint64_t v) { append_chars(out, v); }
void append_fixed(std::string& out, double v) { append_chars(out, v, std::chars_format::fixed); }

}  // namespace canyon::io_detail
