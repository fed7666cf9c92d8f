#pragma once
// Numbers as text, locale-free. Parsing accepts a whole token or nothing; formatting writes the shortest
// text that reads back bit-identical, so text files lose no precision and are byte-identical across runs.
#include <cstdint>
#include <string>
#include <string_view>

namespace canyon::io_detail {

bool parse_number(std::string_view token, float& out);
bool parse_number(std::string_view token, double& out);
bool parse_number(std::string_view token, int64_t& out);
bool parse_number(std::string_view token, uint64_t& out);

void append_number(std::string& out, float v);
void append_number(std::string& out, double v);
void append_number(std::string& out, int64_t v);
void append_number(std::string& out, uint64_t v);
// Shortest exact text without an exponent, for stamps: 1305031102.175304 rather than 1.305031102175304e+09.
void append_fixed(std::string& out, double v);

}  // namespace canyon::io_detail
