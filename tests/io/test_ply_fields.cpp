// PLY files written byte by byte in the test: type names, other elements, both byte orders, CRLF headers.
#include <gtest/gtest.h>

#include "core/io/scan_io.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

PointCloud read_written(const std::string& name, const std::string& bytes) {
  const auto path = test::temp_dir("io_ply_fields") / name;
  test::write_file(path, bytes);
  return read_scan(path);
}

TEST(PlyFields, SizedAndClassicTypeNamesInAscii) {
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment by hand\nelement vertex 2\nproperty float64 x\nproperty float32 y\n"
      "property int32 z\nproperty uint8 ring\nproperty short label\nproperty uchar moving\n"
      "property double scalar_intensity\nproperty int8 extra\nend_header\n"
      "1.25 -2.5 3 15 4 1 0.5 -7\n-1 2 -3 0 9 0 100 127\n";
  const PointCloud c = read_written("types.ply", ply);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0].x, 1.25f);
  EXPECT_EQ(c.points[0].y, -2.5f);
  EXPECT_EQ(c.points[1].z, -3.0f);
  EXPECT_EQ(c.ring, (std::vector<uint16_t>{15, 0}));
  EXPECT_EQ(c.label, (std::vector<uint8_t>{4, 9}));
  EXPECT_EQ(c.moving, (std::vector<uint8_t>{1, 0}));
  EXPECT_EQ(c.intensity, (std::vector<float>{0.5f, 100.0f}));
}

// CloudCompare and meshing tools write faces after the vertices; a scan reader skips them.
TEST(PlyFields, FacesAfterTheVerticesAreIgnored) {
  std::string bin =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
      "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nend_header\n";
  for (int i = 0; i < 3; ++i) {
    test::put(bin, float(i + 1));
    test::put(bin, 0.0f);
    test::put(bin, 0.0f);
  }
  test::put(bin, uint8_t(3));
  for (int i = 0; i < 3; ++i) test::put(bin, int32_t(i));
  const PointCloud c = read_written("faces.ply", bin);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.points[2].x, 3.0f);

  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n4 5 6\n3 0 1 1\n";
  EXPECT_EQ(read_written("faces_ascii.ply", ascii).size(), 2u);
}

TEST(PlyFields, ScalarElementsBeforeTheVerticesAreSkipped) {
  std::string bin =
      "ply\nformat binary_big_endian 1.0\nelement camera 2\nproperty double focal\nproperty uchar id\n"
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty ushort ring\nend_header\n";
  for (int i = 0; i < 2; ++i) {
    test::put(bin, 500.0, true);
    test::put(bin, uint8_t(i), true);
  }
  for (int i = 0; i < 2; ++i) {
    test::put(bin, float(i + 1), true);
    test::put(bin, -1.0f, true);
    test::put(bin, 2.0f, true);
    test::put(bin, uint16_t(300 + i), true);
  }
  const PointCloud c = read_written("camera.ply", bin);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1].x, 2.0f);
  EXPECT_EQ(c.points[1].y, -1.0f);
  EXPECT_EQ(c.ring, (std::vector<uint16_t>{300, 301}));

  const std::string ascii =
      "ply\nformat ascii 1.0\nelement camera 1\nproperty float focal\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n500\n7 8 9\n";
  EXPECT_EQ(read_written("camera_ascii.ply", ascii).points[0].z, 9.0f);
}

TEST(PlyFields, BigEndianValuesOfEveryWidth) {
  std::string bin =
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\nproperty float y\n"
      "property short z\nproperty uint intensity\nproperty char label\nend_header\n";
  test::put(bin, 1.5, true);
  test::put(bin, -2.25f, true);
  test::put(bin, int16_t(-300), true);
  test::put(bin, uint32_t(70000), true);
  test::put(bin, int8_t(5), true);
  const PointCloud c = read_written("be.ply", bin);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.points[0].x, 1.5f);
  EXPECT_EQ(c.points[0].y, -2.25f);
  EXPECT_EQ(c.points[0].z, -300.0f);
  EXPECT_EQ(c.intensity[0], 70000.0f);
  EXPECT_EQ(c.label[0], 5);
}

}  // namespace
}  // namespace canyon
