// Every writer read back by read_scan: all formats and encodings, all attributes, byte-identical output.
#include <gtest/gtest.h>
#include <lzf.h>

#include <cfloat>
#include <functional>
#include <limits>

#include "core/io/scan_io.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

struct Encoding {
  const char* name;
  const char* extension;
  std::function<void(const std::filesystem::path&, const PointCloud&)> write;
};

std::vector<Encoding> all_encodings() {
  using P = std::filesystem::path;
  return {
      {"pcd_ascii", ".pcd", [](const P& p, const PointCloud& c) { write_pcd(p, c, PcdEncoding::kAscii); }},
      {"pcd_binary", ".pcd", [](const P& p, const PointCloud& c) { write_pcd(p, c, PcdEncoding::kBinary); }},
      {"pcd_binary_compressed", ".pcd",
       [](const P& p, const PointCloud& c) { write_pcd(p, c, PcdEncoding::kBinaryCompressed); }},
      {"ply_ascii", ".ply", [](const P& p, const PointCloud& c) { write_ply(p, c, PlyEncoding::kAscii); }},
      {"ply_binary_le", ".ply",
       [](const P& p, const PointCloud& c) { write_ply(p, c, PlyEncoding::kBinaryLittleEndian); }},
      {"ply_binary_be", ".ply",
       [](const P& p, const PointCloud& c) { write_ply(p, c, PlyEncoding::kBinaryBigEndian); }},
  };
}

// Values whose shortest text is long or unusual, so ASCII writers must print them exactly.
PointCloud awkward_cloud() {
  PointCloud c = test::make_cloud(6);
  c.points[0] = {FLT_MAX, -FLT_MAX, 1.0f};
  c.points[1] = {FLT_MIN, std::numeric_limits<float>::denorm_min(), -0.0f};
  c.points[2] = {0.1f, 1.0f / 3.0f, 123456.789f};
  c.intensity[3] = 1e-30f;
  c.time[4] = -1.0e-7f;
  c.ring[5] = 65535;
  c.label[5] = 255;
  return c;
}

TEST(ScanRoundTrip, EveryEncodingKeepsEveryAttribute) {
  const auto dir = test::temp_dir("io_round_trip");
  for (const auto& e : all_encodings()) {
    SCOPED_TRACE(e.name);
    for (const PointCloud& cloud : {test::make_cloud(1000), awkward_cloud()}) {
      const auto path = dir / (std::string(e.name) + e.extension);
      e.write(path, cloud);
      ScanReadReport report;
      test::expect_same_cloud(cloud, read_scan(path, &report));
      EXPECT_EQ(report.points_in_file, cloud.size());
      EXPECT_FALSE(report.has_absolute_time);
    }
  }
}

TEST(ScanRoundTrip, PositionsOnlyStayPositionsOnly) {
  const auto dir = test::temp_dir("io_round_trip_xyz");
  const PointCloud cloud = test::make_cloud(100, false);
  for (const auto& e : all_encodings()) {
    SCOPED_TRACE(e.name);
    const auto path = dir / (std::string(e.name) + e.extension);
    e.write(path, cloud);
    const PointCloud back = read_scan(path);
    test::expect_same_cloud(cloud, back);
    EXPECT_FALSE(back.has_intensity() || back.has_ring() || back.has_time() || back.has_label() || back.has_moving());
  }
}

TEST(ScanRoundTrip, EmptyCloudsRoundTripInPcdAndPly) {
  const auto dir = test::temp_dir("io_round_trip_empty");
  for (const auto& e : all_encodings()) {
    SCOPED_TRACE(e.name);
    const auto path = dir / (std::string(e.name) + e.extension);
    e.write(path, PointCloud{});
    EXPECT_TRUE(read_scan(path).empty());
  }
}

TEST(ScanRoundTrip, KittiBinKeepsPositionsAndIntensity) {
  const auto dir = test::temp_dir("io_round_trip_bin");
  PointCloud cloud = test::make_cloud(500);
  write_kitti_bin(dir / "a.bin", cloud);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.bin"), 500u * 16u);
  PointCloud expected;
  expected.points = cloud.points;
  expected.intensity = cloud.intensity;
  test::expect_same_cloud(expected, read_scan(dir / "a.bin"));

  cloud.intensity.clear();  // written as 0
  write_kitti_bin(dir / "b.bin", cloud);
  const PointCloud back = read_scan(dir / "b.bin");
  EXPECT_EQ(back.intensity, std::vector<float>(500, 0.0f));
}

TEST(ScanRoundTrip, WritersAreByteIdenticalForIdenticalClouds) {
  const auto dir = test::temp_dir("io_deterministic");
  const PointCloud cloud = test::make_cloud(2000);
  for (const auto& e : all_encodings()) {
    SCOPED_TRACE(e.name);
    const auto a = dir / (std::string("first_") + e.name + e.extension);
    const auto b = dir / "sub" / (std::string("second_") + e.name + e.extension);
    std::filesystem::create_directories(b.parent_path());
    e.write(a, cloud);
    e.write(b, PointCloud(cloud));
    EXPECT_EQ(test::read_file(a), test::read_file(b));
  }
}

TEST(ScanRoundTrip, WriteScanPicksTheDefaultEncodingByExtension) {
  const auto dir = test::temp_dir("io_write_scan");
  const PointCloud cloud = test::make_cloud(50);
  write_scan(dir / "a.pcd", cloud);
  write_scan(dir / "a.PLY", cloud);
  write_scan(dir / "a.bin", cloud);
  EXPECT_NE(test::read_file(dir / "a.pcd").find("\nDATA binary_compressed\n"), std::string::npos);
  EXPECT_NE(test::read_file(dir / "a.PLY").find("\nformat binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.bin"), 50u * 16u);
  test::expect_same_cloud(cloud, read_scan(dir / "a.pcd"));
  test::expect_same_cloud(cloud, read_scan(dir / "a.PLY"));
  EXPECT_INPUT_ERROR([&] { write_scan(dir / "a.xyz", cloud); }, "a.xyz", "unknown scan extension '.xyz'");
}

TEST(ScanRoundTrip, PcdHeaderNamesEveryAttribute) {
  const auto dir = test::temp_dir("io_pcd_header");
  write_pcd(dir / "a.pcd", test::make_cloud(3), PcdEncoding::kBinary);
  const std::string text = test::read_file(dir / "a.pcd");
  EXPECT_NE(text.find("FIELDS x y z intensity ring time label moving\nSIZE 4 4 4 4 2 4 1 1\nTYPE F F F F U F U U\n"
                      "COUNT 1 1 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"),
            std::string::npos)
      << text.substr(0, 300);
}

// Checked by hand, not by canyon's reader: PCL's layout is the fields one after another, LZF-compressed.
TEST(ScanRoundTrip, CompressedPcdUsesPclsFieldMajorLayout) {
  const auto dir = test::temp_dir("io_pcd_layout");
  const PointCloud cloud = test::make_cloud(300);
  write_pcd(dir / "a.pcd", cloud, PcdEncoding::kBinaryCompressed);
  const std::string bytes = test::read_file(dir / "a.pcd");
  const std::string data_line = "DATA binary_compressed\n";
  const std::size_t start = bytes.find(data_line) + data_line.size();
  uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, bytes.data() + start, 4);
  std::memcpy(&uncompressed, bytes.data() + start + 4, 4);
  ASSERT_EQ(uncompressed, 300u * (4 * 4 + 2 + 4 + 1 + 1));
  ASSERT_EQ(bytes.size(), start + 8 + compressed);
  std::string raw(uncompressed, '\0');
  ASSERT_EQ(lzf_decompress(bytes.data() + start + 8, compressed, raw.data(), uncompressed), uncompressed);
  for (std::size_t i = 0; i < 300; ++i) {
    float x, y, intensity;
    uint16_t ring;
    std::memcpy(&x, raw.data() + 4 * i, 4);
    std::memcpy(&y, raw.data() + 300 * 4 + 4 * i, 4);
    std::memcpy(&intensity, raw.data() + 300 * 12 + 4 * i, 4);
    std::memcpy(&ring, raw.data() + 300 * 16 + 2 * i, 2);
    ASSERT_EQ(x, cloud.points[i].x);
    ASSERT_EQ(y, cloud.points[i].y);
    ASSERT_EQ(intensity, cloud.intensity[i]);
    ASSERT_EQ(ring, cloud.ring[i]);
  }
}

// Checked by hand: big-endian PLY stores the most significant byte first.
TEST(ScanRoundTrip, BigEndianPlyStoresBigEndianBytes) {
  const auto dir = test::temp_dir("io_ply_be");
  PointCloud cloud = test::make_cloud(2);
  cloud.points[0].x = 1.0f;  // 0x3f800000
  cloud.ring[0] = 0x0102;
  write_ply(dir / "a.ply", cloud, PlyEncoding::kBinaryBigEndian);
  const std::string bytes = test::read_file(dir / "a.ply");
  const std::size_t data = bytes.find("end_header\n") + 11;
  EXPECT_EQ(bytes.substr(data, 4), std::string("\x3f\x80\x00\x00", 4));
  EXPECT_EQ(bytes.substr(data + 16, 2), std::string("\x01\x02", 2));  // after x y z intensity
  test::expect_same_cloud(cloud, read_scan(dir / "a.ply"));
}

TEST(ScanRoundTrip, WritingIntoAMissingDirectoryNamesTheFile) {
  const auto dir = test::temp_dir("io_write_missing");
  EXPECT_INPUT_ERROR([&] { write_scan(dir / "no" / "such.pcd", test::make_cloud(3)); }, "such.pcd", "cannot write");
}

}  // namespace
}  // namespace canyon
