// Feature extraction on real frames: the HDL-32E scan of fast_gicp_pair (x y z intensity, packet order, no ring
// or time) and the five VLP-16 sweeps of nebula_sensor_frames (ring and per-point time fields). The totals are
// printed so they can be quoted.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

#include "core/features/feature_extraction.hpp"
#include "core/io/scan_io.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::features {
namespace {

const char* kHdl32 = "fast_gicp_pair/251370668.pcd";
const char* kVlp16Dir = "nebula_sensor_frames/vlp16_5frames";

float elevation_deg(const Vec3f& p) { return std::atan2(p.z, std::hypot(p.x, p.y)) * 180.0f / float(M_PI); }

std::size_t total(const std::vector<std::size_t>& v) {
  std::size_t n = 0;
  for (const std::size_t x : v) n += x;
  return n;
}

void print_totals(const std::string& name, const FeatureSet& f, const ExtractionReport& report) {
  std::cout << "[features] " << name << ": points " << total(report.ring_points) << ", sharp " << f.sharp.size()
            << ", less-sharp " << f.less_sharp.size() << ", flat " << f.flat.size() << ", less-flat "
            << f.less_flat.size() << ", B.3-masked " << report.masked << "\n";
}

// Per ring: the loam_velodyne quotas of 6 regions, and every count within the ring's points.
void expect_ring_quotas(const ExtractionReport& r, const ExtractionParams& p) {
  for (std::size_t ring = 0; ring < r.ring_points.size(); ++ring) {
    EXPECT_LE(r.ring_sharp[ring], std::size_t(p.sharp * p.regions)) << ring;
    EXPECT_LE(r.ring_less_sharp[ring], std::size_t(p.less_sharp * p.regions)) << ring;
    EXPECT_LE(r.ring_sharp[ring], r.ring_less_sharp[ring]) << ring;
    EXPECT_LE(r.ring_flat[ring], std::size_t(p.flat * p.regions)) << ring;
    EXPECT_LE(r.ring_less_flat[ring] + r.ring_less_sharp[ring], r.ring_points[ring]) << ring;
  }
}

TEST(RealFeatures, Hdl32eScanWithLoamVelodyneParameters) {
  CANYON_REQUIRE_DATA(kHdl32);
  ScanReadReport read;
  const PointCloud scan = read_scan(test::data_dir() / kHdl32, &read);
  std::cout << "[features] HDL-32E file: " << read.points_in_file << " points, " << read.dropped_nonfinite
            << " NaN and " << read.dropped_zero << " zero dropped by read_scan\n";
  ScanLineParams sp;
  sp.fan = lidar_fan("hdl32e");
  const ScanLines lines = make_scan_lines(scan, sp);
  ASSERT_EQ(lines.rings(), 32);
  std::cout << "[features] HDL-32E scan lines: " << lines.size() << " points, " << lines.dropped
            << " outside the fan or the range\n";

  // The computed ring follows the elevation: every ring populated, ring means 4/3 deg apart in order, and each
  // point within its rounded bin.
  const float bin = (sp.fan.upper_deg - sp.fan.lower_deg) / float(sp.fan.rings - 1);
  float previous = -90.0f;
  for (int r = 0; r < 32; ++r) {
    ASSERT_GT(lines.end[r] - lines.begin[r], 1000u) << "ring " << r;
    double sum = 0.0;
    for (std::size_t i = lines.begin[r]; i < lines.end[r]; ++i) {
      const float w = elevation_deg(lines.points[i]);
      ASSERT_LE(std::fabs(w - (sp.fan.lower_deg + bin * float(r))), 0.5f * bin + 1e-3f) << "ring " << r;
      sum += w;
    }
    const float mean = float(sum / double(lines.end[r] - lines.begin[r]));
    if (r > 0) EXPECT_NEAR(mean - previous, 4.0f / 3.0f, 0.1f) << "ring " << r;
    previous = mean;
  }

  // In packet order the HDL-32E fires its lasers interleaved, -30.67, -9.33, -29.33, -8.00, ...: laser j has
  // ring j/2 (even j) or 16 + j/2 (odd j). The computed rings of consecutive returns follow that sequence
  // except where read_scan dropped a no-return point.
  auto next_laser = [](int r) { return r < 16 ? r + 16 : r < 31 ? r - 15 : 0; };
  std::size_t follows = 0;
  for (std::size_t i = 0; i + 1 < scan.size(); ++i) {
    const int r = ring_for_elevation(elevation_deg(scan.points[i]), sp.ring_formula, sp.fan);
    follows += ring_for_elevation(elevation_deg(scan.points[i + 1]), sp.ring_formula, sp.fan) == next_laser(r);
  }
  const double fraction = double(follows) / double(scan.size() - 1);
  std::cout << "[features] HDL-32E rings in firing order for " << 100.0 * fraction << "% of consecutive returns\n";
  EXPECT_GT(fraction, 0.9);

  const ExtractionParams p;  // loam_velodyne
  ExtractionReport report;
  const FeatureSet f = extract_features(lines, p, &report);
  expect_ring_quotas(report, p);
  for (int r = 0; r < 32; ++r) {
    EXPECT_GT(report.ring_flat[r], 0u) << r;
    EXPECT_GT(report.ring_less_flat[r], 0u) << r;
  }
  EXPECT_GT(f.sharp.size(), 32u);
  EXPECT_GT(f.less_sharp.size(), f.sharp.size());
  print_totals("HDL-32E 251370668, loam_velodyne", f, report);

  // Extraction time on this scan: the median of 21 runs.
  std::vector<double> ms;
  for (int k = 0; k < 21; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const FeatureSet again = extract_features(lines, p);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_EQ(again.less_flat.size(), f.less_flat.size());  // deterministic
  }
  std::vector<double> lines_ms;
  for (int k = 0; k < 21; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    (void)make_scan_lines(scan, sp);
    lines_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + 10, ms.end());
  std::nth_element(lines_ms.begin(), lines_ms.begin() + 10, lines_ms.end());
  std::cout << "[features] HDL-32E timing (median of 21): extract_features " << ms[10] << " ms, make_scan_lines "
            << lines_ms[10] << " ms (" << lines.size() << " points)\n";
}

// The A-LOAM and F-LOAM parameter sets of section E on the same scan, for comparison.
TEST(RealFeatures, Hdl32eScanWithAloamAndFloamParameters) {
  CANYON_REQUIRE_DATA(kHdl32);
  const PointCloud scan = read_scan(test::data_dir() / kHdl32);
  ScanLineParams sp;
  sp.fan = lidar_fan("hdl32e");
  sp.ring_formula = RingFormula::kLinearTruncated;
  sp.min_range = 0.3f;
  ScanLines lines = make_scan_lines(scan, sp);
  // A.1's NOTE on real data: truncation moves 15 lasers down onto their lower neighbour's ring (for their
  // nominal elevation), so those rings hold two interleaved lasers and others are left empty.
  std::size_t empty = 0;
  for (int r = 0; r < 32; ++r) empty += lines.begin[r] == lines.end[r];
  std::cout << "[features] HDL-32E truncated ring formula: " << empty << " of 32 rings empty\n";
  EXPECT_GE(empty, 5u);  // 9 on this scan

  ExtractionParams al;
  al.split = RegionSplit::kAloam;
  al.reject_occluded = al.reject_parallel = false;
  al.flat_break_before_mask = true;
  ExtractionReport report;
  FeatureSet f = extract_features(lines, al, &report);
  expect_ring_quotas(report, al);
  print_totals("HDL-32E 251370668, A-LOAM", f, report);

  sp.time_rule = TimeRule::kNone;
  sp.horizontal_range = true;
  sp.min_range = 2.0f;
  sp.max_range = 60.0f;
  lines = make_scan_lines(scan, sp);
  ExtractionParams fl;
  fl.split = RegionSplit::kFloam;
  fl.reject_occluded = fl.reject_parallel = false;
  fl.surfaces_are_the_rest = true;
  fl.min_ring_points = 131;
  fl.less_flat_leaf = 0.0f;
  f = extract_features(lines, fl, &report);
  EXPECT_EQ(f.sharp.size(), f.less_sharp.size());
  EXPECT_EQ(f.flat.size(), f.less_flat.size());
  for (std::size_t r = 0; r < report.ring_points.size(); ++r)
    EXPECT_LE(report.ring_sharp[r], std::size_t(fl.less_sharp * fl.regions)) << r;
  for (const float s : lines.s) ASSERT_EQ(s, 1.0f);
  print_totals("HDL-32E 251370668, F-LOAM", f, report);
}

TEST(RealFeatures, Vlp16FramesWithRingAndTimeFields) {
  CANYON_REQUIRE_DATA(kVlp16Dir);
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(test::data_dir() / kVlp16Dir))
    if (entry.path().extension() == ".pcd") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 5u);
  for (const auto& file : files) {
    const PointCloud scan = read_scan(file);
    ASSERT_TRUE(scan.has_ring());
    ASSERT_TRUE(scan.has_time());
    ScanLineParams sp;
    sp.fan = lidar_fan("vlp16");
    const ScanLines lines = make_scan_lines(scan, sp);
    ASSERT_EQ(lines.rings(), 16) << file;
    // The driver's ring field agrees with the rounded formula on the elevation (VLP-16 rings are 2 deg apart).
    // Ring 0 (-15 deg) has no return in these frames and ring 1 fewer than 20; the others have hundreds.
    EXPECT_EQ(lines.end[0], lines.begin[0]) << file;
    EXPECT_LT(lines.end[1] - lines.begin[1], 30u) << file;
    std::size_t agree = 0;
    for (int r = 0; r < 16; ++r) {
      if (r >= 2) EXPECT_GT(lines.end[r] - lines.begin[r], 250u) << file << " ring " << r;
      for (std::size_t i = lines.begin[r]; i < lines.end[r]; ++i)
        agree += ring_for_elevation(elevation_deg(lines.points[i]), RingFormula::kLinearRounded, sp.fan) == r;
    }
    EXPECT_EQ(agree, lines.size()) << file;
    // Times from the field: the sweep spans (almost) the whole [0, 1].
    const auto [lo, hi] = std::minmax_element(lines.s.begin(), lines.s.end());
    EXPECT_LT(*lo, 0.01f) << file;
    EXPECT_GT(*hi, 0.9f) << file;

    const ExtractionParams p;
    ExtractionReport report;
    const FeatureSet f = extract_features(lines, p, &report);
    expect_ring_quotas(report, p);
    EXPECT_GT(f.sharp.size(), 16u) << file;
    EXPECT_GT(f.flat.size(), 16u * 12u) << file;
    print_totals("VLP-16 " + file.stem().string() + ", loam_velodyne", f, report);
  }
}

}  // namespace
}  // namespace canyon::features
