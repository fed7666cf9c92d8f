// PCD files written byte by byte in the test: any field set, padding, integer and time variants, width 0,
// PCL's compressed layout, ASCII.
#include <gtest/gtest.h>
#include <lzf.h>

#include <cmath>
#include <limits>

#include "core/io/scan_io.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

struct PcdSpec {
  std::string fields, size, type, count;
  std::size_t width, height, points;
  std::string data;
};

std::string header(const PcdSpec& s) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + s.fields + "\nSIZE " + s.size +
         "\nTYPE " + s.type + "\nCOUNT " + s.count + "\nWIDTH " + std::to_string(s.width) + "\nHEIGHT " +
         std::to_string(s.height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(s.points) + "\nDATA " +
         s.data + "\n";
}

PointCloud read_written(const std::string& name, const std::string& bytes, ScanReadReport* report = nullptr) {
  const auto path = test::temp_dir("io_pcd_fields") / name;
  test::write_file(path, bytes);
  return read_scan(path, report);
}

// x y z (F4) then one extra field per point from `extra`.
template <typename T>
std::string xyz_plus(std::size_t n, const std::vector<T>& extra) {
  std::string data;
  for (std::size_t i = 0; i < n; ++i) {
    test::put(data, 1.0f + i);
    test::put(data, 2.0f);
    test::put(data, 3.0f);
    test::put(data, extra[i]);
  }
  return data;
}

void expect_times(const PointCloud& c, const std::vector<double>& expected) {
  ASSERT_EQ(c.time.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(c.time[i], expected[i], 1e-8) << "point " << i;
}

TEST(PcdFields, PaddingAndMultiElementFieldsAreSkipped) {
  // PCL pads x y z to 16 bytes with `_`, and stores normals or histograms as COUNT > 1 fields.
  std::string data;
  for (int i = 0; i < 3; ++i) {
    test::put(data, float(i) + 0.5f);
    test::put(data, -1.0f);
    test::put(data, 2.0f);
    data.append(4, '\x7f');                                // _ U1 x4
    for (int k = 0; k < 3; ++k) test::put(data, 9.0 * k);  // normal F8 x3
    test::put(data, uint16_t(7 + i));                      // ring
    test::put(data, float(10 * i));                        // intensity
  }
  const PointCloud c = read_written("pad.pcd", header({"x y z _ normal ring intensity", "4 4 4 1 8 2 4",
                                                       "F F F U F U F", "1 1 1 4 3 1 1", 3, 1, 3, "binary"}) +
                                                   data);
  ASSERT_EQ(c.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.points[i].x, float(i) + 0.5f);
    EXPECT_EQ(c.points[i].y, -1.0f);
    EXPECT_EQ(c.points[i].z, 2.0f);
    EXPECT_EQ(c.ring[i], 7 + i);
    EXPECT_EQ(c.intensity[i], float(10 * i));
  }
}

TEST(PcdFields, RingFromAnyIntegerType) {
  const std::vector<uint8_t> u1 = {0, 15, 63};
  const std::vector<int32_t> i4 = {1, 127, 200};
  const std::vector<uint64_t> u8 = {2, 31, 64};
  EXPECT_EQ(read_written("u1.pcd",
                         header({"x y z ring", "4 4 4 1", "F F F U", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, u1))
                .ring,
            (std::vector<uint16_t>{0, 15, 63}));
  EXPECT_EQ(read_written("i4.pcd",
                         header({"x y z ring", "4 4 4 4", "F F F I", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, i4))
                .ring,
            (std::vector<uint16_t>{1, 127, 200}));
  EXPECT_EQ(read_written("u8.pcd",
                         header({"x y z ring", "4 4 4 8", "F F F U", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, u8))
                .ring,
            (std::vector<uint16_t>{2, 31, 64}));
}

TEST(PcdFields, IntensityAliasesLabelAndMoving) {
  const std::vector<float> v = {5.0f, 6.0f};
  for (const char* alias : {"intensity", "scalar_intensity", "i"}) {
    const auto c = read_written(
        std::string(alias) + ".pcd",
        header({std::string("x y z ") + alias, "4 4 4 4", "F F F F", "1 1 1 1", 2, 1, 2, "binary"}) + xyz_plus(2, v));
    EXPECT_EQ(c.intensity, v) << alias;
  }
  std::string data;
  for (int i = 0; i < 2; ++i) {
    test::put(data, 1.0f);
    test::put(data, 1.0f);
    test::put(data, 1.0f);
    test::put(data, uint32_t(4 + i));  // label U4
    test::put(data, uint8_t(i));       // moving U1
  }
  const auto c = read_written(
      "label.pcd", header({"x y z label moving", "4 4 4 4 1", "F F F U U", "1 1 1 1 1", 2, 1, 2, "binary"}) + data);
  EXPECT_EQ(c.label, (std::vector<uint8_t>{4, 5}));
  EXPECT_EQ(c.moving, (std::vector<uint8_t>{0, 1}));
}

TEST(PcdFields, RelativeFloatTimesAreKept) {
  const std::vector<float> t = {-0.05f, 0.0f, 0.05f};
  ScanReadReport report;
  const auto c = read_written(
      "time.pcd", header({"x y z time", "4 4 4 4", "F F F F", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, t), &report);
  EXPECT_EQ(c.time, t);
  EXPECT_FALSE(report.has_absolute_time);
}

TEST(PcdFields, AbsoluteDoubleTimesBecomeOffsetsFromTheEarliestPoint) {
  // Velodyne drivers (nebula, velodyne_pointcloud) store seconds since the epoch as a double.
  const std::vector<double> t = {1673400472.2, 1673400472.1, 1673400472.15};
  ScanReadReport report;
  const auto c = read_written(
      "abs.pcd", header({"x y z time_stamp", "4 4 4 8", "F F F F", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, t),
      &report);
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_EQ(report.absolute_time_origin, 1673400472.1);
  ASSERT_EQ(c.time.size(), 3u);
  EXPECT_NEAR(c.time[0], 0.1, 1e-6);
  EXPECT_EQ(c.time[1], 0.0f);
  EXPECT_NEAR(c.time[2], 0.05, 1e-6);
}

TEST(PcdFields, IntegerTimesAreNanoseconds) {
  // Ouster's `t`: U4 nanoseconds from the start of the scan.
  const std::vector<uint32_t> t = {0, 50'000'000, 99'999'000};
  ScanReadReport report;
  const auto c = read_written(
      "ouster.pcd", header({"x y z t", "4 4 4 4", "F F F U", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, t), &report);
  EXPECT_FALSE(report.has_absolute_time);
  expect_times(c, {0.0, 0.05, 0.099999});

  // A U8 `timestamp` of nanoseconds since the epoch keeps nanosecond offsets.
  const std::vector<uint64_t> abs = {1673400472138016708ull, 1673400472138017708ull, 1673400472238016708ull};
  const auto d = read_written(
      "ns.pcd", header({"x y z timestamp", "4 4 4 8", "F F F U", "1 1 1 1", 3, 1, 3, "binary"}) + xyz_plus(3, abs),
      &report);
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_NEAR(report.absolute_time_origin, 1673400472.138016708, 1e-6);
  expect_times(d, {0.0, 1e-6, 0.1});
}

// Integer times of any width, end to end: spans are exact (no int64 overflow, which was undefined for times
// 2^63 ns apart), and a span no scan can have is an error naming the file.
TEST(PcdFields, IntegerTimeSpansCannotOverflow) {
  const auto write_times = [](const std::string& name, const std::string& type, const auto& times) {
    const std::size_t n = times.size();
    const auto path = test::temp_dir("io_pcd_spans") / name;
    test::write_file(path, header({"x y z timestamp", "4 4 4 8", "F F F " + type, "1 1 1 1", n, 1, n, "binary"}) +
                               xyz_plus(n, times));
    return path;
  };
  const std::vector<int64_t> signed_extremes = {std::numeric_limits<int64_t>::min(), 0,
                                                std::numeric_limits<int64_t>::max()};
  const std::vector<uint64_t> unsigned_extremes = {0, std::numeric_limits<uint64_t>::max()};
  const std::vector<double> seconds = {0.0, 1673400472.1};  // one point with no stamp in an absolute scan
  for (const auto& path : {write_times("i8.pcd", "I", signed_extremes), write_times("u8.pcd", "U", unsigned_extremes),
                           write_times("f8.pcd", "F", seconds)}) {
    EXPECT_INPUT_ERROR([&] { read_scan(path); }, path.string(), "per-point times span");
  }

  // Near the top of the unsigned range the order and the nanoseconds survive.
  const uint64_t top = std::numeric_limits<uint64_t>::max();
  ScanReadReport report;
  const auto c = read_scan(write_times("u8_top.pcd", "U", std::vector<uint64_t>{top - 1000, top}), &report);
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_NEAR(report.absolute_time_origin, 18446744073.709550615, 1e-5);  // a double's resolution there
  expect_times(c, {0.0, 1e-6});
  const std::vector<int64_t> before_1907 = {-2'000'000'000'000'000'000, -1'999'999'999'900'000'000};
  const auto d = read_scan(write_times("i8_low.pcd", "I", before_1907), &report);
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_NEAR(report.absolute_time_origin, -2e9, 1e-6);
  expect_times(d, {0.0, 0.1});
}

TEST(PcdFields, RelativeTimeNamesWinOverAbsoluteOnes) {
  std::string data;
  for (uint32_t i = 0; i < 2; ++i) {
    test::put(data, 1.0f);
    test::put(data, 2.0f);
    test::put(data, 3.0f);
    test::put(data, 1673400472.0 + i);  // timestamp F8
    test::put(data, i * 1000u);         // t U4
  }
  ScanReadReport report;
  const auto c = read_written(
      "both.pcd", header({"x y z timestamp t", "4 4 4 8 4", "F F F F U", "1 1 1 1 1", 2, 1, 2, "binary"}) + data,
      &report);
  expect_times(c, {0.0, 1e-6});
  EXPECT_FALSE(report.has_absolute_time);
}

TEST(PcdFields, WidthZeroFallsBackToPoints) {
  const std::vector<float> v = {1.0f, 2.0f, 3.0f, 4.0f};
  const auto c = read_written(
      "w0.pcd", header({"x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 0, 0, 4, "binary"}) + xyz_plus(4, v));
  EXPECT_EQ(c.intensity, v);
}

TEST(PcdFields, OrganisedCloudsUseWidthTimesHeight) {
  const std::vector<float> v = {1, 2, 3, 4, 5, 6};
  const auto c = read_written(
      "org.pcd", header({"x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 3, 2, 6, "binary"}) + xyz_plus(6, v));
  EXPECT_EQ(c.size(), 6u);
}

// PCL's binary_compressed as PCL writes it, built here with liblzf directly: fields one after another
// (padding included), then zeros to the end of the page.
TEST(PcdFields, PclCompressedLayoutWithPaddingAndMixedSizes) {
  const std::size_t n = 500;
  std::string raw;
  for (std::size_t i = 0; i < n; ++i) test::put(raw, 0.25f * i + 1.0f);         // x
  for (std::size_t i = 0; i < n; ++i) test::put(raw, -0.5f * i);                // y
  for (std::size_t i = 0; i < n; ++i) test::put(raw, 3.0f);                     // z
  raw.append(n * 3, '\x55');                                                    // _ U1 x3
  for (std::size_t i = 0; i < n; ++i) test::put(raw, uint16_t(i % 16));         // ring
  for (std::size_t i = 0; i < n; ++i) test::put(raw, 1673400472.0 + 1e-4 * i);  // time_stamp F8
  std::string stream(raw.size() * 2, '\0');
  const unsigned compressed = lzf_compress(raw.data(), raw.size(), stream.data(), stream.size());
  ASSERT_GT(compressed, 0u);
  std::string data;
  test::put(data, uint32_t(compressed));
  test::put(data, uint32_t(raw.size()));
  data += stream.substr(0, compressed);
  data.append(1000, '\0');
  ScanReadReport report;
  const auto c = read_written(
      "pcl.pcd",
      header({"x y z _ ring time_stamp", "4 4 4 1 2 8", "F F F U U F", "1 1 1 3 1 1", n, 1, n, "binary_compressed"}) +
          data,
      &report);
  ASSERT_EQ(c.size(), n);
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_EQ(report.absolute_time_origin, 1673400472.0);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(c.points[i].x, 0.25f * i + 1.0f);
    ASSERT_EQ(c.points[i].y, -0.5f * i);
    ASSERT_EQ(c.ring[i], i % 16);
    ASSERT_NEAR(c.time[i], 1e-4 * i, 1e-6);
  }
}

TEST(PcdFields, AsciiWithIntegersAndNaN) {
  const std::string text = "1.5 -2 3e1 7 0.01\nnan 1 1 3 0.02\n\n4 5 6 65535 -0.03\n";
  ScanReadReport report;
  const auto c = read_written(
      "ascii.pcd", header({"x y z ring time", "4 4 4 2 4", "F F F U F", "1 1 1 1 1", 3, 1, 3, "ascii"}) + text,
      &report);
  EXPECT_EQ(report.points_in_file, 3u);
  EXPECT_EQ(report.dropped_nonfinite, 1u);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0].z, 30.0f);
  EXPECT_EQ(c.ring, (std::vector<uint16_t>{7, 65535}));
  EXPECT_EQ(c.time, (std::vector<float>{0.01f, -0.03f}));
}

}  // namespace
}  // namespace canyon
