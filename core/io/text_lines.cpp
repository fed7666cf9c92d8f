#include "core/io/detail/text_lines.hpp"

namespace canyon::io_detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

bool TextLines::next(std::string_view& line) {
  if (offset_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', offset_);
  const std::size_t next = end == std::string_view::npos ? text_.size() : end + 1;
  if (end == std::string_view::npos) end = text_.size();
  if (end > offset_ && text_[end - 1] == '\r') --end;
  line = text_.substr(offset_, end - offset_);
  offset_ = next;
  ++next_line_number_;
  return true;
}

bool TextLines::next_nonblank(std::string_view& line) {
  while (next(line)) {
    for (char c : line) {
      if (!is_blank(c)) return true;
    }
  }
  return false;
}

void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
}

}  // namespace canyon::io_detail
