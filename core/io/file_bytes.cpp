#include "core/io/detail/file_bytes.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/types/error.hpp"

namespace canyon::io_detail {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void throw_file_error(const std::filesystem::path& path, const std::string& problem) {
  throw InputError("file " + path.string() + ": " + problem);
}

void read_file_bytes(const std::filesystem::path& path, std::string& bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw_file_error(path, "no such file");
  if (std::filesystem::is_directory(status)) throw_file_error(path, "is a directory, not a file");
  FileHandle file(std::fopen(path.c_str(), "rb"));
  if (!file) throw_file_error(path, std::string("cannot open: ") + std::strerror(errno));
  // One spare byte lets the read that finds the end of the file happen without growing the buffer.
  const auto size = std::filesystem::file_size(path, ec);
  bytes.resize(ec ? 1 << 16 : size + 1);
  std::size_t used = 0;
  for (;;) {
    if (used == bytes.size()) bytes.resize(2 * bytes.size());
    const std::size_t got = std::fread(bytes.data() + used, 1, bytes.size() - used, file.get());
    used += got;
    if (got == 0) break;
  }
  bytes.resize(used);
  if (std::ferror(file.get())) throw_file_error(path, std::string("cannot read: ") + std::strerror(errno));
}

std::string read_file_bytes(const std::filesystem::path& path) {
  std::string bytes;
  read_file_bytes(path, bytes);
  return bytes;
}

void write_file_bytes(const std::filesystem::path& path, std::string_view bytes) {
  FileHandle file(std::fopen(path.c_str(), "wb"));
  if (!file) throw_file_error(path, std::string("cannot write: ") + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file.get()) == bytes.size();
  const bool closed = std::fclose(file.release()) == 0;
  if (!written || !closed) throw_file_error(path, std::string("cannot write: ") + std::strerror(errno));
}

}  // namespace canyon::io_detail
