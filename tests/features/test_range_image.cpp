// LeGO-LOAM's range image (shared/docs/loam-family.md B.5 with A.1-A.3's LG rows): projection, ground
// labelling, BFS segmentation and its validity rule, and the segmented cloud, on constructed images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/features/range_image.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A point at azimuth az (deg, counter-clockwise from x), elevation w (deg) and range r.
Vec3f polar(double az, double w, double r) {
  return Vec3f{float(r * std::cos(w * kDeg) * std::cos(az * kDeg)), float(r * std::cos(w * kDeg) * std::sin(az * kDeg)),
               float(r * std::sin(w * kDeg))};
}

// B.5's column formula, evaluated independently in double.
int expected_column(const Vec3f& p, int columns = 1800, double res = 0.2) {
  const double h = std::atan2(double(p.x), double(p.y)) / kDeg;
  int c = int(-std::round((h - 90.0) / res)) + columns / 2;
  return ((c % columns) + columns) % columns;
}

// The centre azimuth of column col (the inverse of B.5's formula): col = round(az / res) + columns / 2.
double column_azimuth(int col, const RangeImageParams& p) { return (col - p.columns / 2) * double(p.ang_res_x_deg); }
// The nominal elevation of row k under the LG formula, mid-bin.
double row_elevation(int k, const RangeImageParams& p) {
  return -double(p.ang_bottom_deg) + (k + 0.5) * double(p.ang_res_y_deg);
}

// A scan with a ring field, built pixel by pixel.
struct ImageScan {
  RangeImageParams p;
  PointCloud scan;
  void add(int row, int col, double range) {
    scan.points.push_back(polar(column_azimuth(col, p), row_elevation(row, p), range));
    scan.ring.push_back(uint16_t(row));
  }
  // A ground plane z = -height for every row whose elevation is negative, up to max_row, in every column.
  void plane(double height, int max_row) {
    for (int row = 0; row <= max_row; ++row) {
      const double w = row_elevation(row, p);
      if (w >= 0.0) continue;
      for (int col = 0; col < p.columns; ++col) add(row, col, height / std::sin(-w * kDeg));
    }
  }
};

TEST(RangeImage, ParamsForKnownSensors) {
  const RangeImageParams h = range_image_params("hdl32e");
  EXPECT_EQ(h.rows, 32);
  EXPECT_EQ(h.columns, 1800);
  EXPECT_FLOAT_EQ(h.ang_res_x_deg, 0.2f);
  EXPECT_FLOAT_EQ(h.ang_res_y_deg, float(41.33 / 31.0));
  EXPECT_FLOAT_EQ(h.ang_bottom_deg, 30.67f);
  EXPECT_EQ(h.ground_rows, 20);
  EXPECT_FLOAT_EQ(h.min_range, 1.0f);
  EXPECT_TRUE(h.use_ring_field);
  const RangeImageParams v = range_image_params("vlp16");
  EXPECT_EQ(v.rows, 16);
  EXPECT_FLOAT_EQ(v.ang_res_y_deg, 2.0f);
  EXPECT_FLOAT_EQ(v.ang_bottom_deg, 15.1f);
  EXPECT_EQ(v.ground_rows, 7);
  EXPECT_THROW(range_image_params("os1-64"), InputError);
}

TEST(RangeImage, ColumnFormulaIncludingTheWrap) {
  const RangeImageParams p;
  struct Case {
    double az;
    int col;
  };
  // az 0 (forward) is the centre column; +-180 wraps to column 0; 179.8 / -179.8 sit either side of the seam.
  for (const Case c : {Case{0.0, 900}, Case{90.0, 1350}, Case{-90.0, 450}, Case{180.0, 0}, Case{179.8, 1799},
                       Case{-179.8, 1}, Case{45.0, 1125}, Case{-0.3, 898}, Case{30.05, 1050}}) {
    const Vec3f q = polar(c.az, -5.0, 10.0);
    EXPECT_EQ(range_image_column(q, p), c.col) << c.az;
    EXPECT_EQ(range_image_column(q, p), expected_column(q)) << c.az;
  }
  for (double az = -180.0; az < 180.0; az += 0.37) {
    const double steps = az / 0.2;
    if (std::fabs(steps - std::floor(steps) - 0.5) < 1e-3) continue;  // float vs double on a column edge
    const Vec3f q = polar(az, 3.0, 20.0);
    const int col = range_image_column(q, p);
    ASSERT_GE(col, 0);
    ASSERT_LT(col, 1800);
    EXPECT_EQ(col, expected_column(q)) << az;
  }
}

TEST(RangeImage, RowFormulaTruncates) {
  const RangeImageParams p;  // HDL-32E: row = int((w + 30.67) / (41.33 / 31))
  for (int k = 0; k < 32; ++k) EXPECT_EQ(range_image_row(polar(10.0, row_elevation(k, p), 15.0), p), k) << k;
  // Just above a bin edge stays in the bin; below the fan is no row; above it neither.
  EXPECT_EQ(range_image_row(polar(0.0, -30.67 + 2 * 41.33 / 31.0 + 0.01, 15.0), p), 2);
  EXPECT_EQ(range_image_row(polar(0.0, -30.67 + 2 * 41.33 / 31.0 - 0.01, 15.0), p), 1);
  EXPECT_EQ(range_image_row(polar(0.0, -33.0, 15.0), p), -1);
  EXPECT_EQ(range_image_row(polar(0.0, 12.0, 15.0), p), -1);
}

TEST(RangeImage, ProjectionLandsInTheFormulaPixelAndTheLastPointWins) {
  ImageScan s;
  const double azimuths[] = {0.0, 90.0, -90.0, 180.0, 179.8, -179.8, 12.34};
  for (const double az : azimuths) {
    s.scan.points.push_back(polar(az, 0.0, 7.0));
    s.scan.ring.push_back(5);
  }
  // Two points for pixel (3, 900): the second (range 9) wins; one nearer than min_range is dropped.
  s.scan.points.push_back(polar(0.0, 0.0, 4.0));
  s.scan.ring.push_back(3);
  s.scan.points.push_back(polar(0.01, 0.0, 9.0));
  s.scan.ring.push_back(3);
  s.scan.points.push_back(polar(50.0, 0.0, 0.5));
  s.scan.ring.push_back(3);
  s.scan.points.push_back(polar(50.0, 0.0, 5.0));
  s.scan.ring.push_back(40);  // no such row
  RangeImage image;
  project(s.scan, s.p, image);
  EXPECT_EQ(image.written, 9u);
  EXPECT_EQ(image.dropped, 2u);
  for (std::size_t k = 0; k < std::size(azimuths); ++k) {
    const Vec3f& q = s.scan.points[k];
    const int col = expected_column(q);
    ASSERT_TRUE(image.has(5, col)) << azimuths[k];
    EXPECT_NEAR(image.range[image.index(5, col)], 7.0f, 1e-4f);
    EXPECT_EQ(image.points[image.index(5, col)].x, q.x);
  }
  EXPECT_NEAR(image.range[image.index(3, 900)], 9.0f, 1e-4f);
  EXPECT_EQ(image.points[image.index(3, 900)].x, s.scan.points[8].x);
  std::size_t filled = 0;
  for (const float r : image.range) filled += r != kNoRange;
  EXPECT_EQ(filled, 8u);

  // Without the ring field the HDL-32E formula gives the row.
  PointCloud no_ring;
  no_ring.points = {polar(0.0, row_elevation(7, s.p), 10.0)};
  project(no_ring, s.p, image);
  EXPECT_TRUE(image.has(7, 900));
}

TEST(RangeImage, ScanWithoutRingFieldForAnUnknownSensorNamesTheRingField) {
  PointCloud scan;
  scan.points = {polar(0.0, -5.0, 10.0), polar(10.0, -5.0, 10.0)};
  RangeImage image;
  try {
    project(scan, ring_field_layout(64, 1024), image);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("`ring`"), std::string::npos) << e.what();
  }
  try {
    range_image_params("os1-64");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("os1-64"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("`ring`"), std::string::npos) << e.what();
  }
  // With a ring field the same layout works.
  scan.ring = {10, 11};
  EXPECT_NO_THROW(project(scan, ring_field_layout(64, 1024), image));
  EXPECT_TRUE(image.has(10, expected_column(scan.points[0], 1024, 360.0 / 1024)));
}

TEST(RangeImage, FlatGroundIsGroundExactlyUpToTheGroundRows) {
  ImageScan s;
  s.plane(1.8, 31);  // rows 0..22 of the HDL-32E fan look down
  RangeImage image;
  project(s.scan, s.p, image);
  label_ground(image, s.p);
  for (int row = 0; row < 32; ++row) {
    std::size_t ground = 0, filled = 0;
    for (int col = 0; col < 1800; ++col) {
      ground += image.ground[image.index(row, col)] == kGround;
      filled += image.has(row, col);
    }
    EXPECT_EQ(filled, row <= 22 ? 1800u : 0u) << row;
    // Pairs (i, i + 1) with i < 20 are tested, so rows 0..20 are ground.
    EXPECT_EQ(ground, row <= s.p.ground_rows ? 1800u : 0u) << row;
  }
  // A gap: the pair (i, i+1) with a missing pixel makes pixel i unknown, overriding the ground from below.
  RangeImage holed;
  ImageScan t;
  t.plane(1.8, 31);
  PointCloud cut;
  for (std::size_t k = 0; k < t.scan.size(); ++k) {
    const bool hole = t.scan.ring[k] == 8 && expected_column(t.scan.points[k]) == 300;
    if (hole) continue;
    cut.points.push_back(t.scan.points[k]);
    cut.ring.push_back(t.scan.ring[k]);
  }
  project(cut, t.p, holed);
  label_ground(holed, t.p);
  EXPECT_EQ(holed.ground[holed.index(7, 300)], kGroundUnknown);
  EXPECT_EQ(holed.ground[holed.index(8, 300)], kGroundUnknown);
  EXPECT_EQ(holed.ground[holed.index(9, 300)], kGround);
  EXPECT_EQ(holed.ground[holed.index(6, 300)], kGround);

  // The segmented cloud thins the ground to every 5th column plus the 5 border columns on each side
  // (j <= 5 or j >= 1795): 360 + 4 + 4 per row.
  segment(image, s.p);
  SegmentedCloud cloud;
  make_segmented_cloud(image, s.p, SweepOrientation{float(-M_PI), float(M_PI)}, cloud);
  std::vector<std::size_t> per_row(32, 0);
  for (std::size_t k = 0; k < cloud.size(); ++k)
    if (cloud.ground[k]) ++per_row[cloud.row[k]];
  for (int row = 0; row <= 20; ++row) EXPECT_EQ(per_row[std::size_t(row)], 368u) << row;
  EXPECT_EQ(cloud.ground_pixels, 21u * 1800u);
}

// Ground on rows 0..20, two boxes standing on it, a 4-pixel cluster and a segment across the column seam.
ImageScan boxes_scene() {
  ImageScan s;
  s.plane(1.8, 20);
  PointCloud& sc = s.scan;
  // The boxes occlude the plane in their columns: drop those plane pixels.
  auto in_box = [](int col) { return (col >= 100 && col <= 150) || (col >= 600 && col <= 660); };
  PointCloud kept;
  for (std::size_t k = 0; k < sc.size(); ++k) {
    if (sc.ring[k] >= 10 && in_box(expected_column(sc.points[k]))) continue;
    kept.points.push_back(sc.points[k]);
    kept.ring.push_back(sc.ring[k]);
  }
  s.scan = kept;
  for (int row = 10; row <= 25; ++row) {
    for (int col = 100; col <= 150; ++col) s.add(row, col, 8.0);
    for (int col = 600; col <= 660; ++col) s.add(row, col, 12.0);
  }
  for (int row = 26; row <= 27; ++row)
    for (int col = 1000; col <= 1001; ++col) s.add(row, col, 5.0);
  for (int row = 24; row <= 28; ++row)
    for (const int col : {1797, 1798, 1799, 0, 1, 2}) s.add(row, col, 6.0);
  return s;
}

TEST(RangeImage, BoxesBecomeSegmentsSmallClustersOutliersAndTheSeamJoins) {
  const ImageScan s = boxes_scene();
  RangeImage image;
  SegmentedCloud cloud;
  segment_scan(s.scan, s.p, image, cloud);
  EXPECT_EQ(image.clusters, 3);
  const int32_t box1 = image.label[image.index(10, 100)], box2 = image.label[image.index(10, 600)];
  const int32_t seam = image.label[image.index(24, 1799)];
  EXPECT_GT(box1, 0);
  EXPECT_GT(box2, 0);
  EXPECT_GT(seam, 0);
  EXPECT_NE(box1, kOutlierLabel);
  EXPECT_NE(box1, box2);
  EXPECT_NE(seam, box1);
  EXPECT_NE(seam, box2);
  for (int row = 10; row <= 25; ++row) {
    for (int col = 100; col <= 150; ++col) EXPECT_EQ(image.label[image.index(row, col)], box1) << row << " " << col;
    for (int col = 600; col <= 660; ++col) EXPECT_EQ(image.label[image.index(row, col)], box2) << row << " " << col;
  }
  for (int row = 24; row <= 28; ++row)
    for (const int col : {1797, 1798, 1799, 0, 1, 2}) EXPECT_EQ(image.label[image.index(row, col)], seam);
  for (int row = 26; row <= 27; ++row)
    for (int col = 1000; col <= 1001; ++col) EXPECT_EQ(image.label[image.index(row, col)], kOutlierLabel);
  // Ground stays out of the clusters.
  EXPECT_EQ(image.label[image.index(5, 120)], -1);
  EXPECT_EQ(image.ground[image.index(5, 120)], kGround);

  // Outlier cloud: the 4-pixel cluster's pixels above row 20 in column 1000 (every 5th column).
  EXPECT_EQ(cloud.outliers.size(), 2u);
  EXPECT_EQ(cloud.clusters, 3);
  EXPECT_EQ(cloud.cluster_pixels, std::size_t(16 * 51 + 16 * 61 + 5 * 6));
  // Row spans: start = first + 4 (LeGO-LOAM's sizeOfSegCloud - 1 + 5), end = last - 5; row-major order.
  int first = 0;
  for (int row = 0; row < 32; ++row) {
    int count = 0;
    for (std::size_t k = 0; k < cloud.size(); ++k) count += cloud.row[k] == row;
    EXPECT_EQ(cloud.row_start[std::size_t(row)], first + 4) << row;
    EXPECT_EQ(cloud.row_end[std::size_t(row)], first + count - 1 - 5) << row;
    first += count;
  }
  for (std::size_t k = 1; k < cloud.size(); ++k) {
    ASSERT_TRUE(cloud.row[k] > cloud.row[k - 1] || (cloud.row[k] == cloud.row[k - 1] && cloud.column[k] > cloud.column[k - 1]));
    EXPECT_GE(cloud.s[k], 0.0f);
    EXPECT_LE(cloud.s[k], 1.0f);
  }
  for (std::size_t k = 0; k < cloud.size(); ++k)
    EXPECT_NEAR(cloud.range[k], std::sqrt(squared_norm(cloud.points[k])), 1e-4f);
}

TEST(RangeImage, ValidityRuleAndItsSeedRowQuirk) {
  RangeImageParams p;
  p.ground_rows = 0;
  auto run = [&](const std::vector<std::pair<int, int>>& pixels) {
    ImageScan s;
    s.p = p;
    for (const auto& [row, col] : pixels) s.add(row, col, 10.0);
    RangeImage image;
    project(s.scan, s.p, image);
    label_ground(image, s.p);
    return segment(image, s.p);
  };
  // 5 points over 3 rows: valid. 4 points over 3 rows: invalid. 30 points in one row: valid.
  EXPECT_EQ(run({{20, 50}, {20, 51}, {21, 50}, {21, 51}, {22, 50}}), 1);
  EXPECT_EQ(run({{20, 50}, {21, 50}, {22, 50}, {22, 51}}), 0);
  std::vector<std::pair<int, int>> line;
  for (int c = 0; c < 30; ++c) line.emplace_back(25, 300 + c);
  EXPECT_EQ(run(line), 1);
  line.pop_back();
  EXPECT_EQ(run(line), 0);
  // LeGO-LOAM counts a row only when a pixel is pushed into it, never for the seed: a plus shape whose top
  // row holds only the seed spans 3 rows but counts 2.
  EXPECT_EQ(run({{20, 50}, {21, 49}, {21, 50}, {21, 51}, {22, 50}}), 0);
}

TEST(RangeImage, JoinTestIsBetaAboveTheta) {
  // Two pixels side by side at ranges d1 > d2 join iff atan2(d2 sin a, d1 - d2 cos a) > 60 deg.
  RangeImageParams p;
  p.ground_rows = 0;
  p.cluster_points = 2;  // any pair is a valid cluster
  const float a = float(0.2 * kDeg), theta = float(60.0 * kDeg);
  for (const double d1 : {10.0, 10.01, 10.019, 10.021, 10.03, 10.2}) {
    ImageScan s;
    s.p = p;
    s.add(20, 500, 10.0);
    s.add(20, 501, d1);
    RangeImage image;
    project(s.scan, s.p, image);
    label_ground(image, s.p);
    segment(image, s.p);
    const float r0 = image.range[image.index(20, 500)], r1 = image.range[image.index(20, 501)];
    const float hi = std::max(r0, r1), lo = std::min(r0, r1);
    const bool join = std::atan2(lo * std::sin(a), hi - lo * std::cos(a)) > theta;
    const int32_t l0 = image.label[image.index(20, 500)], l1 = image.label[image.index(20, 501)];
    // Unjoined, each pixel is a 1-point cluster: both invalid.
    EXPECT_EQ(l0 == l1 && l0 > 0 && l0 != kOutlierLabel, join) << d1;
    EXPECT_EQ(image.clusters, join ? 1 : 0) << d1;
  }
}

}  // namespace
}  // namespace canyon::features
