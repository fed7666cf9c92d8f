#include "core/features/lego_features.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr std::size_t kWindow = 5;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// featureAssociation.cpp calculateSmoothness, in its order of operations.
inline float curvature_at(const float* r, std::size_t i) {
  const float d = r[i - 5] + r[i - 4] + r[i - 3] + r[i - 2] + r[i - 1] - r[i] * 10 + r[i + 1] + r[i + 2] + r[i + 3] +
                  r[i + 4] + r[i + 5];
  return d * d;
}

// (curvature bits, index): the order of a non-negative float, ties by index.
inline uint64_t curvature_key(float c, uint32_t i) {
  uint32_t bits;
  std::memcpy(&bits, &c, sizeof bits);
  return uint64_t(bits) << 32 | i;
}
inline uint32_t key_index(uint64_t key) { return uint32_t(key); }

enum Label : uint8_t { kNone = 0, kEdge = 1, kFlat = 2 };

void reserve(FeatureCloud& cloud, std::size_t n) {
  cloud.points.reserve(n);
  cloud.ring.reserve(n);
  cloud.s.reserve(n);
}

void check(const SegmentedCloud& c, const LegoFeatureParams& p) {
  const std::size_t n = c.size();
  if (c.ground.size() != n || c.column.size() != n || c.row.size() != n || c.range.size() != n || c.s.size() != n)
    throw InputError("segmented cloud: " + std::to_string(n) +
                     " points but the ground, column, row, range and time vectors have " +
                     std::to_string(c.ground.size()) + ", " + std::to_string(c.column.size()) + ", " +
                     std::to_string(c.row.size()) + ", " + std::to_string(c.range.size()) + " and " +
                     std::to_string(c.s.size()) + " entries");
  if (c.row_start.size() != c.row_end.size())
    throw InputError("segmented cloud: " + std::to_string(c.row_start.size()) + " row starts but " +
                     std::to_string(c.row_end.size()) + " ends");
  for (std::size_t r = 0; r < c.row_start.size(); ++r)
    if (c.row_start[r] <= c.row_end[r] && (c.row_start[r] < 0 || c.row_end[r] >= int(n)))
      throw InputError("segmented cloud: row " + std::to_string(r) + " spans [" + std::to_string(c.row_start[r]) +
                       ", " + std::to_string(c.row_end[r]) + "] outside the " + std::to_string(n) + " points");
  if (p.regions < 1 || p.sharp < 0 || p.less_sharp < 0 || p.flat < 0 || p.suppression_span < 0)
    throw InputError("LeGO-LOAM features: regions must be at least 1 and quotas and spans non-negative");
  if (std::isnan(p.edge_threshold) || std::isnan(p.surf_threshold) || std::isnan(p.less_flat_leaf))
    throw InputError("LeGO-LOAM features: NaN threshold or less-flat leaf");
}

inline int column_gap(const SegmentedCloud& c, std::size_t a, std::size_t b) {
  return std::abs(int(c.column[a]) - int(c.column[b]));
}

}  // namespace

float range_curvature(const std::vector<float>& range, std::size_t i) {
  if (i < kWindow || i + kWindow >= range.size())
    throw InputError("range curvature: point " + std::to_string(i) + " has no ±5 neighbours among " +
                     std::to_string(range.size()) + " points");
  return curvature_at(range.data(), i);
}

LegoFeatureExtractor::LegoFeatureExtractor(LegoFeatureParams params) : p_(params) {}

void LegoFeatureExtractor::extract(const SegmentedCloud& c, LegoFeatures& out) {
  check(c, p_);
  FeatureSet& f = out.features;
  for (FeatureCloud* fc : {&f.sharp, &f.less_sharp, &f.flat, &f.less_flat}) {
    fc->points.clear();
    fc->ring.clear();
    fc->s.clear();
  }
  out.outliers = c.outliers;
  out.ground = c.ground_pixels;
  out.segmented = c.cluster_pixels;
  out.clusters = std::size_t(std::max(c.clusters, 0));

  const std::size_t n = c.size();
  const std::size_t rows = c.row_start.size(), regions = std::size_t(p_.regions);
  reserve(f.sharp, rows * regions * std::size_t(p_.sharp));
  reserve(f.less_sharp, rows * regions * std::size_t(p_.less_sharp));
  reserve(f.flat, rows * regions * std::size_t(p_.flat));
  reserve(f.less_flat, n / 2);
  curv_.assign(n, kNaN);
  rejected_.assign(n, 0);
  label_.assign(n, kNone);
  const float* r = c.range.data();
  // calculateSmoothness over the whole cloud: the windows at row ends reach into the neighbouring rows.
  for (std::size_t i = kWindow; i + kWindow < n; ++i) curv_[i] = curvature_at(r, i);

  // markOccludedPoints, i in [5, n - 6).
  for (std::size_t i = kWindow; i + kWindow + 1 < n; ++i) {
    if (p_.reject_occluded && column_gap(c, i + 1, i) < p_.occlusion_column_gap) {
      const float d1 = r[i], d2 = r[i + 1];
      if (d1 - d2 > p_.occlusion_depth)
        std::fill_n(&rejected_[i - kWindow], kWindow + 1, uint8_t(1));
      else if (d2 - d1 > p_.occlusion_depth)
        std::fill_n(&rejected_[i + 1], kWindow + 1, uint8_t(1));
    }
    if (p_.reject_parallel) {
      const float diff1 = std::fabs(r[i - 1] - r[i]), diff2 = std::fabs(r[i + 1] - r[i]);
      if (diff1 > p_.parallel_ratio * r[i] && diff2 > p_.parallel_ratio * r[i]) rejected_[i] = 1;
    }
  }
  picked_ = rejected_;

  const std::size_t span = std::size_t(p_.suppression_span);
  auto suppress = [&](std::size_t i) {
    picked_[i] = 1;
    for (std::size_t l = 1; l <= span && i + l < n; ++l) {
      if (column_gap(c, i + l, i + l - 1) > p_.suppression_column_gap) break;
      picked_[i + l] = 1;
    }
    for (std::size_t l = 1; l <= span && i >= l; ++l) {
      if (column_gap(c, i - l, i - l + 1) > p_.suppression_column_gap) break;
      picked_[i - l] = 1;
    }
  };
  auto push = [&](FeatureCloud& fc, std::size_t i) {
    fc.points.push_back(c.points[i]);
    fc.ring.push_back(float(c.row[i]));
    fc.s.push_back(c.s[i]);
  };
  // A candidate stays a candidate only while unpicked; curvature and ground flag never change.
  auto edge_ok = [&](std::size_t i) { return !picked_[i] && curv_[i] > p_.edge_threshold && !c.ground[i]; };
  auto flat_ok = [&](std::size_t i) { return !picked_[i] && curv_[i] < p_.surf_threshold && c.ground[i]; };

  for (std::size_t row = 0; row < rows; ++row) {
    less_flat_.clear();
    const long S = c.row_start[row], E = c.row_end[row];
    if (S <= E) {
      const long nr = long(regions);
      for (long j = 0; j < nr; ++j) {
        // int arithmetic as LeGO-LOAM (truncation toward zero).
        const long sp = (S * (nr - j) + E * j) / nr;
        const long ep = (S * (nr - 1 - j) + E * (j + 1)) / nr - 1;
        if (sp >= ep) continue;
        const std::size_t lo = std::size_t(sp), last = std::size_t(ep);
        const std::size_t sorted_end = p_.sort_excludes_region_end ? last : last + 1;  // [lo, sorted_end) sorted

        // Edges, largest curvature first (the unsorted region end first under LeGO-LOAM's sort).
        cand_.clear();
        if (sorted_end == last && edge_ok(last)) cand_.push_back(curvature_key(curv_[last], uint32_t(last)));
        const std::size_t head = cand_.size();
        for (std::size_t i = lo; i < sorted_end; ++i)
          if (edge_ok(i)) cand_.push_back(curvature_key(curv_[i], uint32_t(i)));
        std::sort(cand_.begin() + std::ptrdiff_t(head), cand_.end(), std::greater<>());
        int edges = 0;
        for (const uint64_t key : cand_) {
          const uint32_t i = key_index(key);
          if (picked_[i]) continue;
          if (++edges > p_.less_sharp) break;
          label_[i] = kEdge;
          if (edges <= p_.sharp) push(f.sharp, i);
          push(f.less_sharp, i);
          suppress(i);
        }

        // Flats, smallest curvature first (the unsorted region end last).
        cand_.clear();
        for (std::size_t i = lo; i < sorted_end; ++i)
          if (flat_ok(i)) cand_.push_back(curvature_key(curv_[i], uint32_t(i)));
        std::sort(cand_.begin(), cand_.end());
        if (sorted_end == last && flat_ok(last)) cand_.push_back(curvature_key(curv_[last], uint32_t(last)));
        int flats = 0;
        for (const uint64_t key : cand_) {
          if (flats >= p_.flat) break;
          const uint32_t i = key_index(key);
          if (picked_[i]) continue;
          label_[i] = kFlat;
          push(f.flat, i);
          ++flats;
          if (p_.flat_break_before_mask && flats >= p_.flat) break;
          suppress(i);
        }
        for (std::size_t i = lo; i <= last; ++i)
          if (label_[i] != kEdge) less_flat_.push_back(uint32_t(i));
      }
    }
    downsample(c, f.less_flat);
  }
}

// B.4: PCL VoxelGrid over one row's less-flat points: leaves are the global cells floor(p / leaf), emitted in
// VoxelGrid's order (z, then y, then x), each the centroid of its points, ring and time.
void LegoFeatureExtractor::downsample(const SegmentedCloud& c, FeatureCloud& out) {
  if (less_flat_.empty()) return;
  if (!(p_.less_flat_leaf > 0.0f)) {
    for (const uint32_t i : less_flat_) {
      out.points.push_back(c.points[i]);
      out.ring.push_back(float(c.row[i]));
      out.s.push_back(c.s[i]);
    }
    return;
  }
  grid_.begin(p_.less_flat_leaf, "a row");
  for (const uint32_t i : less_flat_) grid_.add(c.points[i], float(c.row[i]), c.s[i]);
  grid_.emit(out);
}

LegoFeatures extract_lego_features(const SegmentedCloud& cloud, const LegoFeatureParams& params) {
  LegoFeatureExtractor extractor(params);
  LegoFeatures out;
  extractor.extract(cloud, out);
  return out;
}

LegoFrontEnd::LegoFrontEnd(RangeImageParams image, LegoFeatureParams features, int threads)
    : ip_(image), threads_(threads), extractor_(features) {}

const LegoFeatures& LegoFrontEnd::process(const PointCloud& scan) {
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const auto t0 = clock::now();
  const SweepOrientation sweep = sweep_orientation(scan);
  project(scan, ip_, image_, threads_);
  const auto t1 = clock::now();
  label_ground(image_, ip_);
  const auto t2 = clock::now();
  segment(image_, ip_);
  const auto t3 = clock::now();
  make_segmented_cloud(image_, ip_, sweep, cloud_, threads_);
  const auto t4 = clock::now();
  extractor_.extract(cloud_, out_);
  const auto t5 = clock::now();
  timing_ = Timing{ms(t0, t1), ms(t1, t2), ms(t2, t3), ms(t3, t4), ms(t4, t5)};
  return out_;
}

LegoFeatures lego_features(const PointCloud& scan, const RangeImageParams& image, const LegoFeatureParams& features) {
  LegoFrontEnd front(image, features);
  front.process(scan);
  return front.features();
}

}  // namespace canyon::features
