#pragma once
// The correspondence searches of the LOAM family (shared/docs/loam-family.md C.1 and C.3), one matcher
// per (stage, feature class). Each turns one feature point into a FeatureFactor at the current pose; the
// backend runs them over all points (Backend::match_features) and accumulates the factors.
//   scan-to-scan (C.1): the last frame's less-sharp / less-flat cloud, searched for the nearest point j
//     (within 5 m), then along the ring-ordered array, at most 2.5 rings away, for the line or plane
//     partners (both on the cloud's ring index, core/features/ring_index.hpp);
//   scan-to-map (C.3): the 5 nearest map points (the 5th within 1 m), a line if their scatter is
//     elongated (largest eigenvalue > 3 x the middle one), a plane if all 5 lie within 0.2 m of the
//     least-squares plane A n = -1.
#include <memory>
#include <utility>
#include <vector>

#include "core/backend/backend.hpp"
#include "core/features/feature_extraction.hpp"
#include "core/features/ring_index.hpp"
#include "core/mapping/feature_map.hpp"
#include "core/search/kdtree.hpp"

namespace canyon::features {

// A previous frame's feature cloud for scan-to-scan matching, kept with its ring index (built on up to
// `threads` threads), whose runs of points on one ring are what the ring walks of C.1 cross (a ring-ordered
// cloud has one run a ring). Throws InputError for a non-finite point or ring.
class ScanReference {
 public:
  ScanReference(FeatureCloud cloud, int threads) : cloud_(std::move(cloud)), index_(cloud_, threads) {}
  const FeatureCloud& cloud() const { return cloud_; }
  const RingIndex& index() const { return index_; }
  std::size_t size() const { return cloud_.size(); }

 private:
  FeatureCloud cloud_;
  RingIndex index_;
};

struct ScanMatchParams {
  float max_squared_distance = 25.0f;  // DISTANCE_SQ_THRESHOLD / nearestFeatureSearchSqDist
  float ring_window = 2.5f;            // NEARBY_SCAN
  // NOTE C.1: loam_velodyne (and LeGO-LOAM) bound the forward walk by the size of the CURRENT feature
  // cloud instead of the reference's. false reproduces it (stopping at the reference's end where the
  // original would read past it); true walks the whole reference.
  bool fixed_forward_bound = false;
};

// Scan-to-scan (C.1). kLine: sharp points against the last less-sharp cloud, the nearest point j and the
// nearest point l on another ring within the window give the line (j, l). kPlane: flat points against the
// last less-flat cloud, j, the nearest l on j's ring and m on another ring span the plane. The originals
// find l and m by walking the ring-ordered cloud from j; the same partners come from searches of the rings
// the walks cross, each point entering if the walks reach it (the first of the least distance in the walks'
// order wins, as there).
class ScanMatcher final : public FeatureMatcher {
 public:
  ScanMatcher(FeatureFactorKind kind, const FeatureCloud& queries, const ScanReference& reference,
              const ScanMatchParams& params);
  std::size_t size() const override { return queries_.size(); }
  FeatureFactor match(std::size_t i, const SweepPose& pose) const override;

 private:
  FeatureFactorKind kind_;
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

// Where a map-bound point finds its neighbours: one class of the feature map, or a cloud (LeGO-LOAM's
// local map of keyframes, rebuilt at each mapping as the original does).
class MapNeighbors {
 public:
  virtual ~MapNeighbors() = default;
  // The k nearest points within sqrt(max_squared_distance), nearest first; how many were found. Thread-safe.
  virtual int nearest(Vec3f q, int k, float max_squared_distance, Vec3f* points, float* squared_distances) const = 0;
  virtual std::size_t size() const = 0;
  // Maps that can list every point within any radius of q (into `out`), in no order, so that nearest_among()
  // on that list answers nearest() for queries close to q. Thread-safe.
  virtual bool gathers() const { return false; }
  virtual void within(Vec3f, float, std::vector<Vec3f>& out) const { out.clear(); }
};

class FeatureMapNeighbors final : public MapNeighbors {
 public:
  FeatureMapNeighbors(const mapping::FeatureMap& map, mapping::FeatureClass cls) : map_(map), cls_(cls) {}
  int nearest(Vec3f q, int k, float max_squared_distance, Vec3f* points, float* squared_distances) const override {
    return map_.nearest(cls_, q, k, max_squared_distance, points, squared_distances);
  }
  std::size_t size() const override { return map_.window_size(cls_); }
  bool gathers() const override { return true; }
  void within(Vec3f q, float max_squared_distance, std::vector<Vec3f>& out) const override {
    map_.within(cls_, q, max_squared_distance, out);
  }

 private:
  const mapping::FeatureMap& map_;
  mapping::FeatureClass cls_;
};

class CloudNeighbors final : public MapNeighbors {
 public:
  CloudNeighbors(std::vector<Vec3f> points, int threads);  // the tree is built on up to `threads` threads
  int nearest(Vec3f q, int k, float max_squared_distance, Vec3f* points, float* squared_distances) const override;
  std::size_t size() const override { return points_->size(); }

 private:
  std::unique_ptr<std::vector<Vec3f>> points_;  // apart, so the tree's reference stays valid
  std::unique_ptr<KdTree> tree_;               // none for an empty cloud
};

// Map-bound points (rigid: their sweep fraction is ignored) against the map's corners (lines) or surfaces
// (planes). The solver moves a query a few centimetres an iteration, and the map does not change while it
// runs: with reuse_neighbors, where the map gathers, a query keeps the map points within a margin of where it
// last searched and finds its neighbours among them until it has moved beyond the margin. The neighbours are
// the map's own. Filling such a ball costs about two searches: it pays when a solve associates the same
// queries several times (loam_velodyne's 10 iterations), not A-LOAM's 2.
class MapMatcher final : public FeatureMatcher {
 public:
  MapMatcher(const std::vector<Vec3f>& queries, const MapNeighbors& map, FeatureFactorKind kind,
             const MapMatchParams& params, bool reuse_neighbors);
  std::size_t size() const override { return queries_.size(); }
  FeatureFactor match(std::size_t i, const SweepPose& pose) const override;

  static constexpr float kMargin = 0.1f;  // m

 private:
  struct Ball {
    Vec3f centre{0, 0, 0};
    bool filled = false;
    std::vector<Vec3f> points;  // the map points within the gate's radius + kMargin of the centre
  };
  int neighbors(std::size_t i, Vec3f q, Vec3f* points, float* squared_distances) const;

  const std::vector<Vec3f>& queries_;
  const MapNeighbors& map_;
  FeatureFactorKind kind_;
  MapMatchParams params_;
  mutable std::vector<Ball> balls_;  // per query; match(i) is the only user of balls_[i]
};

// The line fitted to neighbours (C.3): false when they are not elongated enough.
bool fit_map_line(const Vec3f* points, int n, const MapMatchParams& params, Vec3f& a, Vec3f& b);
// The plane n.x + d = 0 (|n| = 1) fitted to neighbours (C.3): false when one lies beyond the gate.
bool fit_map_plane(const Vec3f* points, int n, const MapMatchParams& params, Vec3f& normal, float& d);

}  // namespace canyon::features
