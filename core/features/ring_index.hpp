#pragma once
// Nearest points of a feature cloud searched on the scan's own geometry, for C.1's scan-to-scan matching.
// A ring (the integer part of `ring`) is a cone of points about the sensor, kept sorted by azimuth. A point
// at azimuth phi lies at least |q_xy| sin|phi - phi_q| from q (the distance to its vertical half-plane), and
// a ring whose elevation tangents span [lo, hi] at least |q| sin of q's angle to that band: a search walks a
// ring both ways from q's azimuth until the bound passes its best, and skips rings whose band lies beyond
// it. Building it sorts each ring by azimuth (a few hundred points); a k-d tree over a 17k-point less-flat
// cloud cost 3-4x as much a frame, and could not answer "the nearest point on this ring".
// Ties go to the lower index, as the k-d tree's (core/search/kdtree.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/features/feature_extraction.hpp"
#include "core/math/distance.hpp"

namespace canyon::features {

// A monotone stand-in for atan2(y, x) taken in [0, 2 pi): in [0, 4), no trigonometry. (0, 0) maps to 0,
// the +x direction.
inline float pseudo_azimuth(float x, float y) {
  const float sum = std::abs(x) + std::abs(y);
  if (!(sum > 0.0f)) return 0.0f;
  const float p = x / sum;
  return y < 0.0f ? 3.0f + p : 1.0f - p;
}

class RingIndex {
 public:
  // Throws InputError for a non-finite point or ring. Keeps no reference to the cloud.
  RingIndex(const FeatureCloud& cloud, int threads);

  // The maximal runs of consecutive points on one ring, in index order.
  struct Run {
    std::size_t begin, end;
    int ring;  // the integer part of `ring`, as the originals compare it
  };
  const std::vector<Run>& runs() const { return runs_; }
  std::size_t run_of(std::size_t k) const { return run_of_[k]; }

  // A query point with what every search from it needs, worked out once.
  struct Probe {
    Vec3f q;
    double xy2;  // |q_xy|^2
    double tan;  // its elevation tangent z / |q_xy|
    float key;   // its azimuth key
  };
  static Probe probe(Vec3f q) {
    return Probe{q, double(q.x) * q.x + double(q.y) * q.y, tangent(q), pseudo_azimuth(q.x, q.y)};
  }

  // The nearest point within sqrt(max_squared_distance), the lowest index of equals; false when none is.
  bool nearest(const Probe& q, float max_squared_distance, uint32_t& index, float& squared_distance) const;

  // Offers visitor.offer(index, squared distance) the points of `ring` from q's azimuth outward until none
  // further can lie within visitor.bound() (a squared distance, which may fall as it goes); points beyond it
  // may be offered too. Nothing for a ring the cloud does not have.
  template <typename Visitor>
  void search(int ring, const Probe& q, Visitor& visitor) const;

 private:
  struct Ring {
    int ring;
    uint32_t begin, end;        // its points in points_
    double tan_lo, tan_hi;      // the band of its elevation tangents z / |xy|
    double scale_lo, scale_hi;  // 1 / (1 + tan^2) at either edge
    uint32_t buckets;           // its kBuckets + 1 bucket starts in buckets_
  };
  const Ring* find(int ring) const;
  // The position in ring r (from its begin) of its first point of azimuth key >= key; n when none is.
  std::size_t first_at_or_after(const Ring& r, float key) const {
    const std::size_t b = std::min(std::size_t(key * (kBuckets / 4.0f)), kBuckets - 1);
    const uint32_t* table = buckets_.data() + r.buckets;
    const float* first = azimuth_.data() + r.begin;
    // A bucket holds a few points: a scan beats a binary search's unpredictable branches.
    std::size_t k = table[b];
    while (k < table[b + 1] && first[k] < key) ++k;
    return k;
  }
  // Each ring's keys are cut into buckets of equal width, their first positions kept: a search starts
  // from a few points rather than a binary search over the ring.
  static constexpr std::size_t kBuckets = 64;
  // A lower bound of the squared distance from q to ring r.
  static double band_bound(const Ring& r, const Probe& q);
  static double tangent(Vec3f p);  // z / |xy|, +-inf on the axis (0 at the origin)
  template <typename Visitor>
  void walk(const Ring& r, const Probe& q, Visitor& visitor) const;

  std::vector<Ring> rings_;      // by ring number
  std::vector<Vec3f> points_;    // ring by ring, each by azimuth
  std::vector<float> azimuth_;   // their sort keys (pseudo_azimuth)
  std::vector<uint32_t> index_;  // their indices in the cloud
  std::vector<uint32_t> buckets_;
  std::vector<Run> runs_;
  std::vector<uint32_t> run_of_;  // each point's run
  // Whether both edges of the bands rise with the ring number (a sensor's rings by elevation).
  bool bands_in_order_ = false;
  // ring_slot_[number - ring_base_]: the ring's place in rings_ (-1: none); empty when the numbers span
  // kMaxRingTable or more, and find() searches rings_ instead.
  static constexpr int64_t kMaxRingTable = 4096;
  int ring_base_ = 0;
  std::vector<int32_t> ring_slot_;
};

// The points of a ring from q's azimuth, both ways round, each way until a point's half-plane bound passes
// the visitor's bound. The bound depends only on the angle to q's azimuth and grows with it up to 180
// degrees, so the points left between the two stops lie beyond it too. In double, where products of floats
// are exact; the margin covers the float rounding of the distances the visitor compares.
template <typename Visitor>
void RingIndex::walk(const Ring& r, const Probe& probe, Visitor& visitor) const {
  const std::size_t n = r.end - r.begin;
  if (n == 0) return;
  const Vec3f q = probe.q;
  const double qx = q.x, qy = q.y, qxy2 = probe.xy2;
  // Whether point k's half-plane bound, |q_xy|^2 sin^2 (cross^2 / |p_xy|^2 within 90 degrees), passes it.
  const auto beyond = [&](std::size_t k) {
    double px = points_[k].x, py = points_[k].y;
    if (px == 0.0 && py == 0.0) px = 1.0;  // on the axis: sorted as the +x direction, bounded as it
    const double limit = double(visitor.bound()) * (1.0 + 1e-5);
    if (qx * px + qy * py <= 0.0) return qxy2 > limit;
    const double cross = qx * py - qy * px;
    return cross * cross > limit * (px * px + py * py);
  };
  const std::size_t start = first_at_or_after(r, probe.key);
  // Positions up from start and down from start - 1, each wrapping round the ring by a comparison rather
  // than a modulo (an integer division a step).
  const std::size_t first = r.begin, last = r.end - 1;
  std::size_t up = first + (start == n ? 0 : start), down = start == 0 ? last : first + start - 1;
  std::size_t taken = 0;
  bool going_up = true, going_down = true;
  while (taken < n && (going_up || going_down)) {
    if (going_up) {
      if (beyond(up)) {
        going_up = false;
      } else {
        visitor.offer(index_[up], squared_distance(points_[up], q));
        up = up == last ? first : up + 1;
        ++taken;
      }
    }
    if (going_down && taken < n) {
      if (beyond(down)) {
        going_down = false;
      } else {
        visitor.offer(index_[down], squared_distance(points_[down], q));
        down = down == first ? last : down - 1;
        ++taken;
      }
    }
  }
}

// q lies at least |q| sin(a) from every point of the band, a being its angle to the band's nearer edge e:
// in tangents, |q_xy|^2 (tan_q - tan_e)^2 / (1 + tan_e^2); 0 inside the band, and for q on the axis.
inline double RingIndex::band_bound(const Ring& r, const Probe& q) {
  if (!(q.xy2 > 0.0)) return 0.0;
  const double gap = q.tan - std::min(std::max(q.tan, r.tan_lo), r.tan_hi);
  return q.xy2 * gap * gap * (q.tan < r.tan_lo ? r.scale_lo : r.scale_hi);
}

template <typename Visitor>
void RingIndex::search(int ring, const Probe& q, Visitor& visitor) const {
  const Ring* r = find(ring);
  if (r && !(band_bound(*r, q) > double(visitor.bound()) * (1.0 + 1e-5))) walk(*r, q, visitor);
}

}  // namespace canyon::features
