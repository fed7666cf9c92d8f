#pragma once
// LeGO-LOAM's front end up to its segmented cloud (shared/docs/loam-family.md, B.5, with A.1-A.3's LG rows):
// the scan projected into a rows x columns range image, ground labelled from the angle between vertically
// neighbouring pixels, the rest clustered by a BFS over the image with the beta > theta join test, and the
// segmented cloud (valid clusters plus thinned ground) in LeGO-LOAM's row-major order, with the per-point
// ground flag, column, range, row and relative time s of A.2's LG variant.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/math/vec.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon::features {

// LeGO-LOAM's utility.h parameters. The defaults are its HDL-32E block.
struct RangeImageParams {
  int rows = 32;                         // N_SCAN
  int columns = 1800;                    // Horizon_SCAN
  float ang_res_x_deg = 0.2f;            // column step
  float ang_res_y_deg = float(41.33 / 31.0);  // row step of the elevation formula and of the vertical join test
  float ang_bottom_deg = 30.67f;         // row = int((elevation + ang_bottom) / ang_res_y), truncated (A.1)
  // The elevation formula describes the sensor's rows. false for a sensor without a known layout: then every
  // scan must carry a `ring` field (and use_ring_field must be on).
  bool elevation_layout = true;
  bool use_ring_field = true;  // useCloudRing: a scan's `ring` field wins over the formula
  float min_range = 1.0f;      // sensorMinimumRange, 3-D range (A.3)
  int ground_rows = 20;        // groundScanInd: pairs (i, i+1) with i < ground_rows are tested
  float mount_angle_deg = 0.0f;
  float ground_angle_deg = 10.0f;     // |alpha - mount| <= this labels both pixels ground
  float segment_theta_deg = 60.0f;    // join a neighbour when beta > theta
  int cluster_points = 30;            // a cluster this large is valid...
  int cluster_min_points = 5;         // ...or one this large (segmentValidPointNum)...
  int cluster_min_rows = 3;           // ...over at least this many rows (segmentValidLineNum)
  int outlier_column_step = 5;        // outliers above the ground rows, every 5th column, go to the outlier cloud
  int ground_column_step = 5;         // the segmented cloud keeps ground pixels of every 5th column...
  int ground_border_columns = 5;      // ...and all of them within 5 columns of the image borders
  // Per-row usable span of the segmented cloud: [first + row_start_margin, last - row_end_margin].
  // LeGO-LOAM's cloudSegmentation sets startRingIndex = sizeOfSegCloud - 1 + 5, i.e. first + 4 (the spec's
  // B.1/B.5 paraphrase says first + 5); endRingIndex = sizeOfSegCloud - 1 - 5 = last - 5.
  int row_start_margin = 4;
  int row_end_margin = 5;
};

// "hdl32e" (the defaults) and "vlp16" (16 rows, ang_res_y 2.0, ang_bottom 15.1, ground rows 7). InputError for
// any other name: such a sensor has no known row layout (see ring_field_layout).
RangeImageParams range_image_params(const std::string& sensor);
// A rows x columns image whose rows come only from the scan's `ring` field (elevation_layout = false); the
// other parameters are the HDL-32E ones.
RangeImageParams ring_field_layout(int rows, int columns);

constexpr float kNoRange = std::numeric_limits<float>::max();  // an empty pixel (LeGO-LOAM's FLT_MAX)
constexpr int32_t kOutlierLabel = 999999;                       // an invalid cluster's pixels

// Ground flag per pixel, as LeGO-LOAM's groundMat.
enum GroundFlag : int8_t { kGroundUnknown = -1, kNotGround = 0, kGround = 1 };

// Row-major: pixel (row, col) is row * columns + col, as LeGO-LOAM's index j + i * Horizon_SCAN. The buffers
// are reused from scan to scan.
struct RangeImage {
  int rows = 0, columns = 0;
  std::vector<float> range;    // kNoRange where no point landed
  std::vector<Vec3f> points;   // the last point written to each pixel
  std::vector<int8_t> ground;  // GroundFlag
  // After segment(): -1 ground or empty, k >= 1 the k-th valid cluster, kOutlierLabel an invalid cluster.
  std::vector<int32_t> label;
  std::size_t written = 0;  // points written into a pixel (overwritten ones included)
  std::size_t dropped = 0;  // points outside every pixel: non-finite, nearer than min_range, row outside
  int clusters = 0;         // valid clusters after segment()

  std::size_t index(int row, int col) const { return std::size_t(row) * std::size_t(columns) + std::size_t(col); }
  bool has(int row, int col) const { return range[index(row, col)] != kNoRange; }

  // BFS workspace (preallocated once per image size).
  std::vector<uint32_t> queue;
  std::vector<uint8_t> row_seen;
  // Projection workspace: each input point's pixel (-1: none) and range.
  std::vector<int32_t> pixel_of;
  std::vector<float> range_of;
};

// A.1's LG row of a point from its elevation: int((w + ang_bottom) / ang_res_y), -1 outside [0, rows).
int range_image_row(const Vec3f& p, const RangeImageParams& params);
// B.5's column: -round((atan2(x, y)[deg] - 90) / ang_res_x) + columns / 2, wrapped into [0, columns).
int range_image_column(const Vec3f& p, const RangeImageParams& params);

// Throws InputError on bad parameters, a `ring` field of the wrong length, or a scan without a `ring` field
// (or with use_ring_field off) when the params have no elevation layout. The pixels are found on up to
// `threads` threads (here and in make_segmented_cloud's times); the results are the same for any count.
void project(const PointCloud& scan, const RangeImageParams& params, RangeImage& image, int threads = 1);
// B.5 ground labelling. As LeGO-LOAM, a pair with an empty pixel sets the lower pixel to kGroundUnknown, which
// overrides a kGround it got from the pair below it.
void label_ground(RangeImage& image, const RangeImageParams& params);
// B.5 BFS segmentation of the pixels that are neither ground nor empty; returns the valid clusters.
int segment(RangeImage& image, const RangeImageParams& params);

// Start and end orientation of the sweep (A.2 step 1) from the first and last finite points of the raw scan.
struct SweepOrientation {
  float start = 0.0f, end = 0.0f;
};
SweepOrientation sweep_orientation(const PointCloud& scan);

// The segmented cloud (B.5) in LeGO-LOAM's order: row by row, column by column.
struct SegmentedCloud {
  std::vector<Vec3f> points;
  std::vector<uint8_t> ground;   // 1: a ground pixel
  std::vector<uint16_t> column;  // image column
  std::vector<uint16_t> row;
  std::vector<float> range;
  std::vector<float> s;  // relative time in [0, 1] (A.2, LG: the halfPassed rule over these points in order)
  // Per row: usable span [row_start[r], row_end[r]] of indices into the cloud (may be empty or negative for a
  // row with few points: then start > end).
  std::vector<int> row_start, row_end;
  std::vector<Vec3f> outliers;  // invalid-cluster pixels above the ground rows, every 5th column
  std::size_t ground_pixels = 0;   // pixels labelled ground in the image (before the thinning)
  std::size_t cluster_pixels = 0;  // non-ground pixels of valid clusters (all of them are in the cloud)
  int clusters = 0;
  std::size_t size() const { return points.size(); }
  void clear();
};

void make_segmented_cloud(const RangeImage& image, const RangeImageParams& params, const SweepOrientation& sweep,
                          SegmentedCloud& out, int threads = 1);

// project + label_ground + segment + make_segmented_cloud.
void segment_scan(const PointCloud& scan, const RangeImageParams& params, RangeImage& image, SegmentedCloud& out,
                  int threads = 1);

}  // namespace canyon::features
