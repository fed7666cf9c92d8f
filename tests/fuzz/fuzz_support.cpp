#include "tests/fuzz/fuzz_support.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace canyon::fuzz {

const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/canyon-fuzz-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (mkdtemp(name.data()) == nullptr) fail("cannot make a directory from " + pattern);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return std::filesystem::path(name.data());
  }();
  return dir;
}

std::filesystem::path write_input(const uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = scratch_dir() / name;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  const bool written = file != nullptr && std::fwrite(data, 1, size, file) == size;
  if (file == nullptr || std::fclose(file) != 0 || !written) fail("cannot write " + path.string());
  return path;
}

void fail(const std::string& what) {
  std::fprintf(stderr, "canyon fuzz: %s\n", what.c_str());
  std::abort();
}

void check_cloud(const PointCloud& cloud) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3f& p = cloud.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      fail("point " + std::to_string(i) + " of a returned cloud is not finite");
    }
  }
  try {
    check_consistent(cloud, "a returned cloud");
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

void check_trajectory(const Trajectory& trajectory) {
  if (trajectory.stamps.size() != trajectory.poses.size()) fail("a trajectory's stamps and poses differ in count");
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    if (!trajectory.poses[i].matrix().allFinite() || !std::isfinite(trajectory.stamps[i])) {
      fail("pose " + std::to_string(i) + " of a returned trajectory is not finite");
    }
  }
}

}  // namespace canyon::fuzz
