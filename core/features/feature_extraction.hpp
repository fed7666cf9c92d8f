#pragma once
// LOAM-family feature extraction (shared/docs/loam-family.md, section B): per-ring curvature (B.1),
// occlusion and parallel-beam rejection (B.3), sub-regions with quotas and neighbour suppression (B.2),
// less-flat downsampling (B.4), and F-LOAM's edge/surface split (B.6). One extractor; each variant is a
// parameter set (core/odometry/feature_variant.cpp).
#include <cstddef>
#include <string>
#include <vector>

#include "core/features/scan_lines.hpp"

namespace canyon::features {

// How a ring's usable span [S, E] is cut into regions (B.2).
enum class RegionSplit {
  kLoam,   // loam_velodyne, lio-mapping, LeGO-LOAM: sp = (S(n-j) + Ej)/n, ep = (S(n-1-j) + E(j+1))/n - 1
  kAloam,  // A-LOAM: sp = S + (E-S)j/n, ep = S + (E-S)(j+1)/n - 1
  kFloam   // F-LOAM: L = floor(T/n), T = N - 10, sector j = [Lj, L(j+1)-1], the last ends at T-1
};

struct ExtractionParams {
  int regions = 6;
  RegionSplit split = RegionSplit::kLoam;
  int sharp = 2;          // per region: the largest-curvature points above threshold...
  int less_sharp = 20;    // ...of which the first `sharp` are sharp, all are less-sharp
  int flat = 4;           // the smallest-curvature points below threshold
  float threshold = 0.1f;  // on the curvature of B.1 (m^2)
  int suppression_span = 5;           // neighbours masked on each side of a selected point...
  float suppression_gap_sq = 0.05f;   // ...walking while consecutive points are within this (m^2)
  bool reject_occluded = true;        // B.3 test 1
  bool reject_parallel = true;        // B.3 test 2
  // B.3: loam_velodyne still runs test 2 after an occlusion that masks the far side ahead (i+1..i+6);
  // lio-mapping skips it there as after the other branch.
  bool parallel_after_far_mask = true;
  // NOTE B.2: A-LOAM and LeGO-LOAM break out of the flat loop before masking the 4th flat point's
  // neighbours; loam_velodyne masks all of them. true = the A-LOAM behaviour.
  bool flat_break_before_mask = false;
  bool surfaces_are_the_rest = false;  // F-LOAM: no flat class; every non-edge point of a sector is a surface
  std::size_t min_ring_points = 0;     // F-LOAM: rings with fewer points (131) give no features
  float less_flat_leaf = 0.2f;         // per-ring voxel grid of the less-flat points (centroids); <= 0: none
};

// Feature points with the ring and relative time they came from.
struct FeatureCloud {
  std::vector<Vec3f> points;
  std::vector<float> ring;  // float: a downsampled point carries its leaf's mean
  std::vector<float> s;
  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

// sharp is a subset of less_sharp; flat is a subset of less_flat before its downsampling. F-LOAM fills
// sharp = less_sharp = its edges and flat = less_flat = its surfaces.
struct FeatureSet {
  FeatureCloud sharp, less_sharp, flat, less_flat;
};

// Per-ring diagnostics for tests and for `canyon inspect`-style reports.
struct ExtractionReport {
  std::vector<std::size_t> ring_points, ring_sharp, ring_less_sharp, ring_flat, ring_less_flat;
  std::size_t masked = 0;  // points masked by B.3 before selection
};

// The rings are extracted on up to `threads` threads; the result is the same for any count.
FeatureSet extract_features(const ScanLines& lines, const ExtractionParams& params, ExtractionReport* report = nullptr,
                            int threads = 1);

// B.1: || sum_{j=1..5} (p[i+j] + p[i-j]) - 10 p[i] ||^2, i.e. over the 10 neighbours of p[i] in `points`.
// The caller guarantees 5 <= i < points.size() - 5.
float curvature(const std::vector<Vec3f>& points, std::size_t i);

}  // namespace canyon::features
