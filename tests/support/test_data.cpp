#include "tests/support/test_data.hpp"

#include <cstdlib>
#include <random>

namespace canyon::test {

std::filesystem::path data_dir() {
  const char* env = std::getenv("CANYON_DATA");
  if (env == nullptr || *env == '\0') return {};
  std::filesystem::path p(env);
  if (!std::filesystem::is_directory(p)) return {};
  return p;
}

std::filesystem::path bin_dir() {
  const char* env = std::getenv("CANYON_BIN_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(CANYON_DEFAULT_BIN_DIR);
}

std::filesystem::path temp_dir(const std::string& name) {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("canyon_" + name + "_" + std::to_string(rd()) + "_" + std::to_string(rd()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace canyon::test
