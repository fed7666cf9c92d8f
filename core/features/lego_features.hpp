#pragma once
// LeGO-LOAM's feature extraction over its segmented cloud (shared/docs/loam-family.md, B.1-B.5 with LG's rules,
// featureAssociation.cpp): range curvature, the occlusion and parallel tests on ranges, 6 regions per row,
// edges from non-ground points only, flats from ground points only, neighbour suppression that stops at a
// column gap, and the per-row less-flat voxel grid. LegoFrontEnd runs the whole front end on a scan.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/features/feature_extraction.hpp"
#include "core/features/leaf_grid.hpp"
#include "core/features/range_image.hpp"

namespace canyon::features {

struct LegoFeatureParams {
  int regions = 6;      // sectionsTotal
  int sharp = 2;        // edgeFeatureNum
  int less_sharp = 20;  // includes the sharp ones
  int flat = 4;         // surfFeatureNum
  float edge_threshold = 0.1f;  // on the range curvature (m^2)
  float surf_threshold = 0.1f;
  int suppression_span = 5;         // neighbours masked on each side of a selected point...
  int suppression_column_gap = 10;  // ...walking while consecutive points are at most this many columns apart
  bool reject_occluded = true;
  int occlusion_column_gap = 10;  // the occlusion test runs on neighbours fewer than this many columns apart
  float occlusion_depth = 0.3f;   // m
  bool reject_parallel = true;
  float parallel_ratio = 0.02f;   // |r_{i-1} - r_i| > ratio r_i and |r_{i+1} - r_i| > ratio r_i
  // NOTE B.2: LeGO-LOAM breaks out of the flat loop before masking the 4th flat's neighbours.
  bool flat_break_before_mask = true;
  // LeGO-LOAM sorts cloudSmoothness over [sp, ep) but walks [sp, ep]: the region's last point is visited first
  // for edges and last for flats, whatever its curvature. false: the whole region is sorted.
  bool sort_excludes_region_end = true;
  float less_flat_leaf = 0.2f;  // per-row voxel grid (centroids); <= 0: none
};

struct LegoFeatures {
  FeatureSet features;          // ring = image row; s from the segmented cloud
  std::vector<Vec3f> outliers;  // the segmented cloud's outlier cloud
  std::size_t ground = 0;       // pixels labelled ground (before the segmented cloud's thinning)
  std::size_t segmented = 0;    // non-ground pixels in valid clusters
  std::size_t clusters = 0;     // valid clusters
};

// B.1, LG: (sum_{j=+-1..+-5} range[i+j] - 10 range[i])^2, summed in LeGO-LOAM's order. InputError unless
// 5 <= i < range.size() - 5.
float range_curvature(const std::vector<float>& range, std::size_t i);

// Reusable buffers; one instance per thread.
class LegoFeatureExtractor {
 public:
  explicit LegoFeatureExtractor(LegoFeatureParams params = {});
  // Throws InputError when the cloud's per-point vectors or row spans disagree with its size.
  void extract(const SegmentedCloud& cloud, LegoFeatures& out);
  const LegoFeatureParams& params() const { return p_; }
  // After extract(), per segmented point: its curvature (NaN without a full window), whether B.3 masked it,
  // and whether it was masked at the end (B.3, selected, or suppressed).
  const std::vector<float>& curvature() const { return curv_; }
  const std::vector<uint8_t>& rejected() const { return rejected_; }
  const std::vector<uint8_t>& picked() const { return picked_; }

 private:
  void downsample(const SegmentedCloud& cloud, FeatureCloud& out);
  LegoFeatureParams p_;
  std::vector<float> curv_;
  std::vector<uint8_t> rejected_, picked_, label_;
  std::vector<uint64_t> cand_;
  std::vector<uint32_t> less_flat_;
  LeafGrid grid_;
};

LegoFeatures extract_lego_features(const SegmentedCloud& cloud, const LegoFeatureParams& params = {});

// The whole front end with its buffers kept between scans: segment_scan, then the extractor.
class LegoFrontEnd {
 public:
  // The range image's per-point passes run on up to `threads` threads.
  explicit LegoFrontEnd(RangeImageParams image = {}, LegoFeatureParams features = {}, int threads = 1);
  const LegoFeatures& process(const PointCloud& scan);
  const RangeImage& image() const { return image_; }
  const SegmentedCloud& segmented() const { return cloud_; }
  const LegoFeatures& features() const { return out_; }
  struct Timing {  // milliseconds of the last process()
    double project = 0, ground = 0, segment = 0, cloud = 0, features = 0;
    double total() const { return project + ground + segment + cloud + features; }
  };
  const Timing& timing() const { return timing_; }

 private:
  RangeImageParams ip_;
  int threads_;
  RangeImage image_;
  SegmentedCloud cloud_;
  LegoFeatureExtractor extractor_;
  LegoFeatures out_;
  Timing timing_;
};

// One scan, no buffers kept.
LegoFeatures lego_features(const PointCloud& scan, const RangeImageParams& image = {},
                           const LegoFeatureParams& features = {});

}  // namespace canyon::features
