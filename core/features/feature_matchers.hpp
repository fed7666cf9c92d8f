#pragma once
// The correspondence searches of the LOAM family (shared/docs/loam-family.md C.1 and C.3), one matcher
// per (stage, feature class). Each turns one feature point into a FeatureFactor at the current pose; the
// backend runs them over all points (Backend::match_features) and accumulates the factors.
//   scan-to-scan (C.1): the last frame's less-sharp / less-flat cloud, searched by a k-d tree for the
//     nearest point j (within 5 m), then along the ring-ordered array, at most 2.5 rings away, for the
//     line or plane partners;
//   scan-to-map (C.3): the 5 nearest map points (the 5th within 1 m), a line if their scatter is
//     elongated (largest eigenvalue > 3 x the middle one), a plane if all 5 lie within 0.2 m of the
//     least-squares plane A n = -1.
#include <memory>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/features/feature_extraction.hpp"
#include "core/mapping/feature_map.hpp"
#include "core/search/kdtree.hpp"

namespace canyon::features {

// A previous frame's feature cloud, kept with its k-d tree for scan-to-scan matching.
class ScanReference {
 public:
  explicit ScanReference(FeatureCloud cloud);
  const FeatureCloud& cloud() const { return *cloud_; }
  const KdTree& tree() const { return *tree_; }  // only when size() > 0
  std::size_t size() const { return cloud_->size(); }

 private:
  std::unique_ptr<FeatureCloud> cloud_;  // owned apart, so the tree's reference to its points stays valid
  std::unique_ptr<KdTree> tree_;  // none for an empty cloud
};

struct ScanMatchParams {
  float max_squared_distance = 25.0f;  // DISTANCE_SQ_THRESHOLD / nearestFeatureSearchSqDist
  float ring_window = 2.5f;            // NEARBY_SCAN
  // NOTE C.1: loam_velodyne (and LeGO-LOAM) bound the forward walk by the size of the CURRENT feature
  // cloud instead of the reference's. false reproduces it (stopping at the reference's end where the
  // original would read past it); true walks the whole reference.
  bool fixed_forward_bound = false;
};

// Sharp points against the last less-sharp cloud: the nearest point j and the nearest point l on another
// ring within the window give the line (j, l).
class ScanEdgeMatcher final : public FeatureMatcher {
 public:
  ScanEdgeMatcher(const FeatureCloud& queries, const ScanReference& reference, const ScanMatchParams& params);
  std::size_t size() const override { return queries_.size(); }
  FeatureFactor match(std::size_t i, const SweepPose& pose) const override;

 private:
  const FeatureCloud& queries_;
  const ScanReference& reference_;
  ScanMatchParams params_;
};

// Flat points against the last less-flat cloud: j, the nearest l on j's ring and m on another ring span
// the plane.
class ScanPlaneMatcher final : public FeatureMatcher {
 public:
  ScanPlaneMatcher(const FeatureCloud& queries, const ScanReference& reference, const ScanMatchParams& params);
  std::size_t size() const override { return queries_.size(); }
  FeatureFactor match(std::size_t i, const SweepPose& pose) const override;

 private:
  const FeatureCloud& queries_;
  const ScanReference& reference_;
  ScanMatchParams params_;
};

struct MapMatchParams {
  int neighbors = 5;
  float max_squared_distance = 1.0f;  // of the farthest neighbour
  float edge_ratio = 3.0f;            // largest eigenvalue over the middle one
  float line_half_length = 0.1f;      // the virtual line points c +- 0.1 u
  float plane_gate = 0.2f;            // every neighbour within this of the fitted plane
};

// Map-bound points (rigid: their sweep fraction is ignored) against the map's corners or surfaces.
class MapMatcher final : public FeatureMatcher {
 public:
  MapMatcher(const std::vector<Vec3f>& queries, const mapping::FeatureMap& map, mapping::FeatureClass cls,
             const MapMatchParams& params);
  std::size_t size() const override { return queries_.size(); }
  FeatureFactor match(std::size_t i, const SweepPose& pose) const override;

 private:
  const std::vector<Vec3f>& queries_;
  const mapping::FeatureMap& map_;
  mapping::FeatureClass cls_;
  MapMatchParams params_;
};

// The line fitted to neighbours (C.3): false when they are not elongated enough.
bool fit_map_line(const Vec3f* points, int n, const MapMatchParams& params, Vec3f& a, Vec3f& b);
// The plane n.x + d = 0 (|n| = 1) fitted to neighbours (C.3): false when one lies beyond the gate.
bool fit_map_plane(const Vec3f* points, int n, const MapMatchParams& params, Vec3f& normal, float& d);

}  // namespace canyon::features
