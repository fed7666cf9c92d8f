// The real scans in $CANYON_DATA: files written by PCL, by the nebula driver, by CloudCompare and by KITTI's
// tools must give the values of their binary originals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "tests/io/io_fixtures.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

std::filesystem::path data(const std::string& sub) { return test::data_dir() / sub; }

const char* kVlp16Frame = "nebula_sensor_frames/vlp16_5frames/1673400472138016708.pcd";
const char* kHdl32Target = "fast_gicp_pair/251370668.pcd";

TEST(RealScans, PclCompressedVlp16MatchesTheBinaryOriginal) {
  CANYON_REQUIRE_DATA("pcl_written/vlp16_binary_compressed.pcd");
  CANYON_REQUIRE_DATA(kVlp16Frame);
  ScanReadReport original_report, report;
  const PointCloud original = read_scan(data(kVlp16Frame), &original_report);
  const PointCloud compressed = read_scan(data("pcl_written/vlp16_binary_compressed.pcd"), &report);
  EXPECT_EQ(report.points_in_file, 14673u);
  test::expect_same_cloud(original, compressed);  // times included, bit for bit
  EXPECT_TRUE(report.has_absolute_time);
  EXPECT_EQ(report.absolute_time_origin, original_report.absolute_time_origin);
}

TEST(RealScans, PclCompressedHdl32MatchesTheBinaryOriginal) {
  CANYON_REQUIRE_DATA("pcl_written/hdl32_binary_compressed.pcd");
  CANYON_REQUIRE_DATA(kHdl32Target);
  ScanReadReport report;
  const PointCloud original = read_scan(data(kHdl32Target));
  test::expect_same_cloud(original, read_scan(data("pcl_written/hdl32_binary_compressed.pcd"), &report));
  EXPECT_EQ(report.points_in_file, 69088u);
}

// PCL's ASCII writer printed 7 significant digits (0.016789214... as 0.01678921) and the double time_stamp as
// 1.6734e+09, so positions agree to 7 digits and the times are lost; intensity and ring are exact.
TEST(RealScans, PclAsciiVlp16MatchesTheBinaryOriginalToItsPrintedPrecision) {
  CANYON_REQUIRE_DATA("pcl_written/vlp16_ascii.pcd");
  CANYON_REQUIRE_DATA(kVlp16Frame);
  const PointCloud original = read_scan(data(kVlp16Frame));
  const PointCloud ascii = read_scan(data("pcl_written/vlp16_ascii.pcd"));
  ASSERT_EQ(ascii.size(), original.size());
  // Half a unit of the 7th digit, plus the rounding of the printed decimal to the nearest float.
  auto seven_digits = [](float a, float b) {
    if (a == b) return true;
    const double half_unit = 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(double(a)))) - 6);
    return std::abs(double(a) - double(b)) <= half_unit + std::abs(std::nextafter(b, 2 * b) - b);
  };
  for (std::size_t i = 0; i < original.size(); ++i) {
    const Vec3f a = original.points[i], b = ascii.points[i];
    ASSERT_TRUE(seven_digits(a.x, b.x) && seven_digits(a.y, b.y) && seven_digits(a.z, b.z))
        << "point " << i << ": " << a.x << " " << a.y << " " << a.z << " vs " << b.x << " " << b.y << " " << b.z;
  }
  EXPECT_EQ(ascii.intensity, original.intensity);
  EXPECT_EQ(ascii.ring, original.ring);
  EXPECT_EQ(ascii.time.size(), ascii.size());
}

TEST(RealScans, NebulaVlp16FramesKeepRingAndTime) {
  CANYON_REQUIRE_DATA("nebula_sensor_frames/vlp16_5frames");
  const Sequence seq = open_sequence(data("nebula_sensor_frames/vlp16_5frames"));
  ASSERT_EQ(seq.scans.size(), 5u);
  EXPECT_EQ(seq.stamp_source, "file names (ns)");
  for (std::size_t f = 0; f < seq.scans.size(); ++f) {
    SCOPED_TRACE(seq.scans[f].filename().string());
    ScanReadReport report;
    const PointCloud c = read_scan(seq.scans[f], &report);  // header WIDTH 0, POINTS N
    EXPECT_GT(c.size(), 14000u);
    EXPECT_LT(c.size(), 15500u);
    ASSERT_TRUE(c.has_ring());
    ASSERT_TRUE(c.has_time());
    ASSERT_TRUE(c.has_intensity());
    EXPECT_LE(*std::max_element(c.ring.begin(), c.ring.end()), 15);  // VLP-16: rings 0..15
    std::vector<uint16_t> rings = c.ring;
    std::sort(rings.begin(), rings.end());
    EXPECT_GE(std::unique(rings.begin(), rings.end()) - rings.begin(), 12);
    const auto [lo, hi] = std::minmax_element(c.time.begin(), c.time.end());
    EXPECT_EQ(*lo, 0.0f);
    EXPECT_GT(*hi, 0.09f);
    EXPECT_LT(*hi, 0.11f);
    EXPECT_TRUE(report.has_absolute_time);
    EXPECT_NEAR(report.absolute_time_origin, seq.stamps[f], 0.2);  // the driver names frames by their stamp
  }
}

// The same two HDL-32E scans as fast_gicp's binary PCD and as small_gicp's CloudCompare PLY.
TEST(RealScans, FastGicpPcdAndSmallGicpPlyGiveTheSamePoints) {
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  CANYON_REQUIRE_DATA("small_gicp_pair");
  const std::pair<const char*, const char*> pairs[] = {{"fast_gicp_pair/251370668.pcd", "small_gicp_pair/target.ply"},
                                                       {"fast_gicp_pair/251371071.pcd", "small_gicp_pair/source.ply"}};
  for (const auto& [pcd, ply] : pairs) {
    SCOPED_TRACE(pcd);
    ScanReadReport pcd_report, ply_report;
    const PointCloud a = read_scan(data(pcd), &pcd_report);
    const PointCloud b = read_scan(data(ply), &ply_report);
    test::expect_same_cloud(a, b);
    EXPECT_EQ(pcd_report.points_in_file, ply_report.points_in_file);
    const std::size_t dropped = pcd_report.dropped_nonfinite + pcd_report.dropped_zero;
    EXPECT_GT(dropped, 3000u);  // ~5k no-return beams
    EXPECT_LT(dropped, 7000u);
    EXPECT_EQ(a.size() + dropped, pcd_report.points_in_file);
  }
}

TEST(RealScans, KittiBinsLoad) {
  CANYON_REQUIRE_DATA("kitti_hdl64_seq8/velodyne");
  const Sequence seq = open_sequence(data("kitti_hdl64_seq8"));
  ASSERT_EQ(seq.scans.size(), 8u);
  EXPECT_EQ(seq.scans[0].filename(), "000000.bin");
  EXPECT_EQ(seq.stamp_source, "period");
  EXPECT_DOUBLE_EQ(seq.stamps[7], 0.7);
  ScanReadReport report;
  const PointCloud first = read_scan(seq.scans[0], &report);
  EXPECT_EQ(report.points_in_file, 124668u);
  EXPECT_EQ(std::filesystem::file_size(seq.scans[0]), 124668u * 16u);
  for (const auto& scan : seq.scans) {
    const PointCloud c = read_scan(scan);
    EXPECT_GT(c.size(), 100000u);
    const auto [lo, hi] = std::minmax_element(c.intensity.begin(), c.intensity.end());
    EXPECT_GE(*lo, 0.0f);
    EXPECT_LE(*hi, 256.0f);
  }
}

// Everything read from a real file survives canyon's own writers in every encoding.
TEST(RealScans, RealScansRoundTripThroughEveryWriter) {
  CANYON_REQUIRE_DATA(kVlp16Frame);
  const PointCloud original = read_scan(data(kVlp16Frame));
  const auto dir = test::temp_dir("io_real_round_trip");
  write_pcd(dir / "a.pcd", original, PcdEncoding::kAscii);
  write_pcd(dir / "b.pcd", original, PcdEncoding::kBinary);
  write_pcd(dir / "c.pcd", original, PcdEncoding::kBinaryCompressed);
  write_ply(dir / "d.ply", original, PlyEncoding::kAscii);
  write_ply(dir / "e.ply", original, PlyEncoding::kBinaryBigEndian);
  for (const char* name : {"a.pcd", "b.pcd", "c.pcd", "d.ply", "e.ply"}) {
    SCOPED_TRACE(name);
    test::expect_same_cloud(original, read_scan(dir / name));
  }
}

}  // namespace
}  // namespace canyon
