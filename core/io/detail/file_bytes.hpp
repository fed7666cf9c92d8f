#pragma once
// Whole-file reads and writes: scans and trajectories are parsed from memory, never value by value from a stream.
#include <filesystem>
#include <string>
#include <string_view>

namespace canyon::io_detail {

// Throws InputError "file <path>: <problem>", the one shape of every I/O error message.
[[noreturn]] void throw_file_error(const std::filesystem::path& path, const std::string& problem);

// The file's bytes, into `out` (replaced); throws when it is missing, a directory or unreadable.
void read_file_bytes(const std::filesystem::path& path, std::string& out);
std::string read_file_bytes(const std::filesystem::path& path);

// Replaces the file with `bytes`; throws when it cannot be written completely.
void write_file_bytes(const std::filesystem::path& path, std::string_view bytes);

}  // namespace canyon::io_detail
