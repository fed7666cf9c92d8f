#include "tests/io/io_fixtures.hpp"

#include <fstream>
#include <random>
#include <sstream>

#include "core/types/error.hpp"

namespace canyon::test {

PointCloud make_cloud(std::size_t n, bool attributes, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-50.0f, 50.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) cloud.points.push_back({coord(rng), coord(rng), 1.0f + unit(rng)});
  if (!attributes) return cloud;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.intensity.push_back(255.0f * unit(rng));
    cloud.ring.push_back(static_cast<uint16_t>(rng() % 128));
    cloud.time.push_back(0.1f * static_cast<float>(i) / static_cast<float>(n) - 0.05f);
    cloud.label.push_back(static_cast<uint8_t>(rng() % 10));
    cloud.moving.push_back(static_cast<uint8_t>(rng() % 2));
  }
  return cloud;
}

void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string input_error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

void expect_same_cloud(const PointCloud& expected, const PointCloud& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(expected.points[i].x, actual.points[i].x) << "point " << i;
    ASSERT_EQ(expected.points[i].y, actual.points[i].y) << "point " << i;
    ASSERT_EQ(expected.points[i].z, actual.points[i].z) << "point " << i;
  }
  EXPECT_EQ(expected.intensity, actual.intensity);
  EXPECT_EQ(expected.ring, actual.ring);
  EXPECT_EQ(expected.time, actual.time);
  EXPECT_EQ(expected.label, actual.label);
  EXPECT_EQ(expected.moving, actual.moving);
}

}  // namespace canyon::test
