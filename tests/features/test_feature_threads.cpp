// The front end's scan lines and features are the same for any thread count (core/parallel/host_tasks.hpp),
// on the real scans: the HDL-32E scan with the azimuth clock (its half-turn lands inside one of the blocks)
// and lio-mapping's full-turn clock, and the VLP-16 sweeps with ring and time fields.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/features/feature_extraction.hpp"
#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::features {
namespace {

void expect_same_points(const std::vector<Vec3f>& a, const std::vector<Vec3f>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << what << " point " << i;
    ASSERT_EQ(a[i].y, b[i].y) << what << " point " << i;
    ASSERT_EQ(a[i].z, b[i].z) << what << " point " << i;
  }
}

void expect_same(const ScanLines& a, const ScanLines& b, const char* what) {
  EXPECT_EQ(a.begin, b.begin) << what;
  EXPECT_EQ(a.end, b.end) << what;
  EXPECT_EQ(a.dropped, b.dropped) << what;
  EXPECT_EQ(a.ring, b.ring) << what;
  EXPECT_EQ(a.s, b.s) << what;
  expect_same_points(a.points, b.points, what);
}

void expect_same(const FeatureCloud& a, const FeatureCloud& b, const char* what) {
  EXPECT_EQ(a.ring, b.ring) << what;
  EXPECT_EQ(a.s, b.s) << what;
  expect_same_points(a.points, b.points, what);
}

// Lines and features at 1 thread against 2, 3 and 8.
void expect_thread_independent(const PointCloud& scan, const ScanLineParams& sp, const ExtractionParams& p) {
  const ScanLines lines = make_scan_lines(scan, sp, 1);
  ExtractionReport report;
  const FeatureSet f = extract_features(lines, p, &report, 1);
  ASSERT_GT(f.less_flat.size(), 0u);
  for (int threads : {2, 3, 8}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    expect_same(make_scan_lines(scan, sp, threads), lines, "scan lines");
    ExtractionReport r;
    const FeatureSet g = extract_features(lines, p, &r, threads);
    expect_same(g.sharp, f.sharp, "sharp");
    expect_same(g.less_sharp, f.less_sharp, "less sharp");
    expect_same(g.flat, f.flat, "flat");
    expect_same(g.less_flat, f.less_flat, "less flat");
    EXPECT_EQ(r.ring_points, report.ring_points);
    EXPECT_EQ(r.ring_sharp, report.ring_sharp);
    EXPECT_EQ(r.ring_less_sharp, report.ring_less_sharp);
    EXPECT_EQ(r.ring_flat, report.ring_flat);
    EXPECT_EQ(r.ring_less_flat, report.ring_less_flat);
    EXPECT_EQ(r.masked, report.masked);
  }
}

TEST(FeatureThreads, Hdl32eAzimuthAndFullTurnClocks) {
  const char* file = "fast_gicp_pair/251370668.pcd";
  CANYON_REQUIRE_DATA(file);
  const PointCloud scan = read_scan(test::data_dir() / file);
  ScanLineParams sp;
  sp.fan = lidar_fan("hdl32e");
  const ScanLines lines = make_scan_lines(scan, sp);
  // The clock's two branches both occur: times before and after the half-turn.
  std::size_t late = 0;
  for (const float s : lines.s) late += s > 0.6f;
  ASSERT_GT(late, lines.size() / 4);
  ASSERT_LT(late, lines.size() * 3 / 4);
  expect_thread_independent(scan, sp, ExtractionParams{});
  sp.time_rule = TimeRule::kFullTurn;
  ExtractionParams lio;
  lio.parallel_after_far_mask = false;
  lio.regions = 8;
  expect_thread_independent(scan, sp, lio);
  sp.time_rule = TimeRule::kNone;
  ExtractionParams floam;
  floam.split = RegionSplit::kFloam;
  floam.surfaces_are_the_rest = true;
  floam.less_flat_leaf = 0.0f;
  expect_thread_independent(scan, sp, floam);
}

TEST(FeatureThreads, Vlp16RingAndTimeFields) {
  const char* dir = "nebula_sensor_frames/vlp16_5frames";
  CANYON_REQUIRE_DATA(dir);
  for (const auto& entry : std::filesystem::directory_iterator(test::data_dir() / dir)) {
    if (entry.path().extension() != ".pcd") continue;
    SCOPED_TRACE(entry.path().string());
    ScanLineParams sp;
    sp.fan = lidar_fan("vlp16");
    expect_thread_independent(read_scan(entry.path()), sp, ExtractionParams{});
  }
}

// A failing ring (a point beyond the less-flat grid's reach) gives the same error at any thread count.
TEST(FeatureThreads, ErrorsDoNotDependOnThreads) {
  PointCloud scan;
  for (int ring = 0; ring < 32; ++ring) {
    const float elevation = (-30.67f + 4.0f / 3.0f * float(ring)) * float(M_PI) / 180.0f;
    for (int k = 0; k < 400; ++k) {
      const float azimuth = 2.0f * float(M_PI) * float(k) / 400.0f;
      const float range = ring == 20 ? 1e6f : 10.0f;
      scan.points.push_back({range * std::cos(elevation) * std::cos(azimuth),
                             range * std::cos(elevation) * std::sin(azimuth), range * std::sin(elevation)});
    }
  }
  ScanLineParams sp;
  sp.fan = lidar_fan("hdl32e");
  sp.max_range = 1e7f;
  const ScanLines lines = make_scan_lines(scan, sp);
  std::string serial;
  try {
    extract_features(lines, ExtractionParams{}, nullptr, 1);
  } catch (const InputError& e) {
    serial = e.what();
  }
  ASSERT_FALSE(serial.empty()) << "a point 1e6 m away should not fit the 0.2 m less-flat grid";
  for (int threads : {2, 4}) {
    try {
      extract_features(lines, ExtractionParams{}, nullptr, threads);
      ADD_FAILURE() << threads << " threads: no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), serial) << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace canyon::features
