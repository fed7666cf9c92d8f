#pragma once
// Line-by-line walking of text inside a file's bytes, with line numbers for error messages.
#include <cstddef>
#include <string_view>
#include <vector>

namespace canyon::io_detail {

class TextLines {
 public:
  // `first_line_number` is the number of the line that starts at `offset` (1-based).
  TextLines(std::string_view text, std::size_t offset = 0, std::size_t first_line_number = 1)
      : text_(text), offset_(offset), next_line_number_(first_line_number) {}

  // The next line without its end-of-line ("\n" or "\r\n"); false at the end of the text.
  bool next(std::string_view& line);
  // The next line holding something other than blanks.
  bool next_nonblank(std::string_view& line);
  // Number of the line last returned.
  std::size_t line_number() const { return next_line_number_ - 1; }
  // Offset of the first byte after the line last returned.
  std::size_t offset() const { return offset_; }
  std::size_t remaining_bytes() const { return offset_ < text_.size() ? text_.size() - offset_ : 0; }
  // The line last returned ran to the end of the text without a line end: a file cut short inside it.
  bool ended_inside_line() const { return offset_ == text_.size() && !text_.empty() && text_.back() != '\n'; }

 private:
  std::string_view text_;
  std::size_t offset_;
  std::size_t next_line_number_;
};

// The blank-separated words of a line, written into `words` (cleared first).
void split_words(std::string_view line, std::vector<std::string_view>& words);

}  // namespace canyon::io_detail
