// LeGO-LOAM's front end on real scans: the VLP-16 frames (ring field) and the HDL-32E scan (LG's formula)
// land in the exact formula pixels, and their cluster, ground and feature counts and times are printed so
// they can be quoted.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/features/lego_features.hpp"
#include "core/features/range_image.hpp"
#include "core/io/scan_io.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::features {
namespace {


void print(const std::string& name, const PointCloud& scan, const LegoFrontEnd& front) {
  const LegoFeatures& f = front.features();
  const FeatureSet& s = f.features;
  std::cout << "[lego] " << name << ": " << scan.size() << " points, " << front.image().written << " in the image, "
            << f.clusters << " clusters, " << f.ground << " ground pixels, " << f.segmented << " cluster pixels, "
            << front.segmented().size() << " segmented, " << f.outliers.size() << " outliers; sharp "
            << s.sharp.size() << ", less-sharp " << s.less_sharp.size() << ", flat " << s.flat.size()
            << ", less-flat " << s.less_flat.size() << "\n";
}

// Median of repeated runs: per stage and the total.
void time_front_end(const std::string& name, const PointCloud& scan, LegoFrontEnd& front) {
  std::vector<double> seg, feat, proj, total, ground, bfs, cloud;
  for (int k = 0; k < 21; ++k) {
    front.process(scan);
    const auto& t = front.timing();
    proj.push_back(t.project);
    ground.push_back(t.ground);
    bfs.push_back(t.segment);
    cloud.push_back(t.cloud);
    seg.push_back(t.ground + t.segment + t.cloud);
    feat.push_back(t.features);
    total.push_back(t.total());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::cout << "[lego] " << name << " timing (median of 21): projection " << median(proj)
            << " ms, ground+segmentation+cloud " << median(seg) << " ms (" << median(ground) << " + " << median(bfs)
            << " + " << median(cloud) << "), features " << median(feat) << " ms, total " << median(total) << " ms\n";
}

// min_ground: a share of the image's points. The VLP-16 frames are indoor, the sensor on a stand: its lowest ring
// sees nothing and the floor shows only in a few rows, so it has little ground and at times no flat point.
void expect_sensible(const LegoFrontEnd& front, std::size_t min_ground_percent) {
  const LegoFeatures& f = front.features();
  const SegmentedCloud& c = front.segmented();
  EXPECT_GT(f.clusters, 5u);
  EXPECT_GT(f.ground, front.image().written * min_ground_percent / 100);
  EXPECT_GT(f.segmented, front.image().written / 10);
  EXPECT_FALSE(f.features.sharp.empty());
  if (min_ground_percent >= 10) EXPECT_FALSE(f.features.flat.empty());
  EXPECT_FALSE(f.features.less_flat.empty());
  for (const float s : c.s) {
    ASSERT_GE(s, 0.0f);
    ASSERT_LE(s, 1.0f);
  }
  // Ground points lie below the sensor.
  std::size_t below = 0, ground = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.ground[k]) {
      ++ground;
      below += c.points[k].z < 0.0f;
    }
  EXPECT_GT(below, ground * 9 / 10);
}

// The projection's fast pixel search gives the pixels of the exact formulas (range_image_row/column).
void expect_exact_pixels(const PointCloud& scan, const RangeImageParams& p, const RangeImage& image) {
  std::vector<float> range(image.range.size(), kNoRange);
  for (std::size_t k = 0; k < scan.size(); ++k) {
    const Vec3f& q = scan.points[k];
    const int row = scan.has_ring() ? (scan.ring[k] < p.rows ? int(scan.ring[k]) : -1) : range_image_row(q, p);
    const int col = range_image_column(q, p);
    const float r = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (row < 0 || col < 0 || r < p.min_range) continue;
    range[image.index(row, col)] = r;
  }
  std::size_t differ = 0;
  for (std::size_t k = 0; k < range.size(); ++k) differ += range[k] != image.range[k];
  EXPECT_EQ(differ, 0u);
}

TEST(LegoReal, Vlp16Frames) {
  const char* dir = "nebula_sensor_frames/vlp16_5frames";
  CANYON_REQUIRE_DATA(dir);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(test::data_dir() / dir))
    if (e.path().extension() == ".pcd") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  LegoFrontEnd front(range_image_params("vlp16"));
  for (const auto& file : files) {
    const PointCloud scan = read_scan(file);
    ASSERT_TRUE(scan.has_ring());
    front.process(scan);
    expect_exact_pixels(scan, range_image_params("vlp16"), front.image());
    print("VLP-16 " + file.filename().string(), scan, front);
    expect_sensible(front, 1);
  }
  time_front_end("VLP-16 " + files.back().filename().string(), read_scan(files.back()), front);
}

TEST(LegoReal, Hdl32eScanByTheFormula) {
  const char* file = "fast_gicp_pair/251370668.pcd";
  CANYON_REQUIRE_DATA(file);
  const PointCloud scan = read_scan(test::data_dir() / file);
  ASSERT_FALSE(scan.has_ring());
  LegoFrontEnd front(range_image_params("hdl32e"));
  front.process(scan);
  expect_exact_pixels(scan, range_image_params("hdl32e"), front.image());
  print("HDL-32E 251370668", scan, front);
  expect_sensible(front, 10);
  time_front_end("HDL-32E 251370668", scan, front);
}

}  // namespace
}  // namespace canyon::features

namespace canyon::features {
namespace {

bool same_points(const std::vector<Vec3f>& a, const std::vector<Vec3f>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].x == b[i].x && a[i].y == b[i].y && a[i].z == b[i].z)) return false;
  return true;
}

// The range image's per-point passes on several threads (core/parallel/host_tasks.hpp) give the one-thread
// segmented cloud, times and features, on the HDL-32E scan (by the formula) and a VLP-16 sweep (ring field).
TEST(LegoReal, FrontEndDoesNotDependOnThreads) {
  const char* hdl = "fast_gicp_pair/251370668.pcd";
  CANYON_REQUIRE_DATA(hdl);
  std::vector<std::pair<PointCloud, std::string>> scans{{read_scan(test::data_dir() / hdl), "hdl32e"}};
  const auto vlp = test::data_dir() / "nebula_sensor_frames/vlp16_5frames";
  if (std::filesystem::exists(vlp))
    for (const auto& e : std::filesystem::directory_iterator(vlp))
      if (e.path().extension() == ".pcd") {
        scans.push_back({read_scan(e.path()), "vlp16"});
        break;
      }
  for (const auto& [scan, sensor] : scans) {
    LegoFrontEnd one(range_image_params(sensor), {}, 1);
    one.process(scan);
    for (int threads : {2, 3}) {
      LegoFrontEnd many(range_image_params(sensor), {}, threads);
      many.process(scan);
      SCOPED_TRACE(sensor + ", " + std::to_string(threads) + " threads");
      EXPECT_EQ(many.image().pixel_of, one.image().pixel_of);
      EXPECT_EQ(many.image().range, one.image().range);
      EXPECT_TRUE(same_points(many.segmented().points, one.segmented().points));
      EXPECT_EQ(many.segmented().s, one.segmented().s);
      const FeatureSet &a = many.features().features, &b = one.features().features;
      EXPECT_TRUE(same_points(a.sharp.points, b.sharp.points));
      EXPECT_TRUE(same_points(a.less_sharp.points, b.less_sharp.points));
      EXPECT_TRUE(same_points(a.flat.points, b.flat.points));
      EXPECT_TRUE(same_points(a.less_flat.points, b.less_flat.points));
      EXPECT_EQ(a.less_flat.s, b.less_flat.s);
    }
  }
}

}  // namespace
}  // namespace canyon::features
