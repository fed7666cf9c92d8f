#include "core/features/feature_matchers.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/math/distance.hpp"
#include "core/math/sym3_eigen.hpp"

namespace canyon::features {
namespace {

constexpr int kMaxNeighbors = 16;

FeatureFactor no_factor(const FeatureCloud& q, std::size_t i) {
  return FeatureFactor{q.points[i], q.s[i], FeatureFactorKind::kNone, {0, 0, 0}, {0, 0, 0}};
}

// The ring of reference point k as the originals compare it: int(intensity), the integer part.
int ring_of(const FeatureCloud& c, std::size_t k) { return int(c.ring[k]); }

// Where the forward walk from the nearest point stops (NOTE C.1).
std::size_t forward_bound(const ScanMatchParams& p, std::size_t queries, std::size_t reference) {
  return p.fixed_forward_bound ? reference : std::min(queries, reference);
}

// A lower bound of the float squared distance from q to any point in the block: the box's distance, less a
// margin wider than the rounding of either computation.
float lower_bound(const RingBlock& b, Vec3f q) {
  const float v[3] = {q.x, q.y, q.z};
  float d = 0.0f;
  for (int a = 0; a < 3; ++a) {
    const float gap = std::max({0.0f, b.lo[a] - v[a], v[a] - b.hi[a]});
    d += gap * gap;
  }
  return d * (1.0f - 1e-5f);
}

// C.1's walks along the ring-ordered reference from the nearest point j: forward over k = j+1 .. bound-1 and
// backward over k = j-1 .. 0, each ending at the first point beyond the ring window. visit(k, ring, d) sees
// the points in the originals' order, but for whole blocks inside the window that limit(min_ring, max_ring)
// shows useless: no point of theirs can come strictly closer than the bests its rings compete for, so the
// same partners are found.
template <typename Limit, typename Visit>
void walk_forward(const ScanReference& ref, Vec3f q, std::size_t j, std::size_t bound, int scan, float window,
                  const Limit& limit, const Visit& visit) {
  constexpr std::size_t B = RingBlock::kPoints;
  for (std::size_t k = j + 1; k < bound;) {
    if (k % B == 0 && k / B < ref.blocks().size() && k + B <= bound) {
      const RingBlock& b = ref.blocks()[k / B];
      if (!(b.max_ring > scan + window) && lower_bound(b, q) >= limit(b.min_ring, b.max_ring)) {
        k += B;
        continue;
      }
    }
    const int ring = ring_of(ref.cloud(), k);
    if (ring > scan + window) break;
    visit(k, ring, squared_distance(ref.cloud().points[k], q));
    ++k;
  }
}

template <typename Limit, typename Visit>
void walk_backward(const ScanReference& ref, Vec3f q, std::size_t j, int scan, float window, const Limit& limit,
                   const Visit& visit) {
  constexpr std::size_t B = RingBlock::kPoints;
  for (std::size_t k = j; k-- > 0;) {
    if ((k + 1) % B == 0 && k / B < ref.blocks().size()) {
      const RingBlock& b = ref.blocks()[k / B];
      if (!(b.min_ring < scan - window) && lower_bound(b, q) >= limit(b.min_ring, b.max_ring)) {
        k -= B - 1;
        continue;
      }
    }
    const int ring = ring_of(ref.cloud(), k);
    if (ring < scan - window) break;
    visit(k, ring, squared_distance(ref.cloud().points[k], q));
  }
}

}  // namespace

ScanReference::ScanReference(FeatureCloud cloud, int threads)
    : cloud_(std::make_unique<FeatureCloud>(std::move(cloud))),
      tree_(cloud_->empty() ? nullptr : std::make_unique<KdTree>(cloud_->points, threads)) {
  const FeatureCloud& c = *cloud_;
  blocks_.resize(c.size() / RingBlock::kPoints);
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    RingBlock& box = blocks_[b];
    const std::size_t first = b * RingBlock::kPoints;
    const Vec3f& p0 = c.points[first];
    box = {{p0.x, p0.y, p0.z}, {p0.x, p0.y, p0.z}, ring_of(c, first), ring_of(c, first)};
    for (std::size_t k = first + 1; k < first + RingBlock::kPoints; ++k) {
      const float v[3] = {c.points[k].x, c.points[k].y, c.points[k].z};
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::min(box.lo[a], v[a]);
        box.hi[a] = std::max(box.hi[a], v[a]);
      }
      box.min_ring = std::min(box.min_ring, ring_of(c, k));
      box.max_ring = std::max(box.max_ring, ring_of(c, k));
    }
  }
}

ScanMatcher::ScanMatcher(FeatureFactorKind kind, const FeatureCloud& queries, const ScanReference& reference,
                         const ScanMatchParams& params)
    : kind_(kind), queries_(queries), reference_(reference), params_(params) {}

FeatureFactor ScanMatcher::match(std::size_t i, const SweepPose& pose) const {
  FeatureFactor f = no_factor(queries_, i);
  if (reference_.size() == 0) return f;
  // TransformToStart, then the nearest reference point j within the gate.
  const Vec3f q = apply(interpolate_pose(pose, f.s), f.point);
  uint32_t j;
  float dj;
  if (!reference_.tree().nearest(q, params_.max_squared_distance, j, dj)) return f;
  return kind_ == FeatureFactorKind::kLine ? line(f, q, j) : plane(f, q, j);
}

// The line partner l: the nearest point on another ring within the window.
FeatureFactor ScanMatcher::line(FeatureFactor f, Vec3f q, uint32_t j) const {
  const FeatureCloud& ref = reference_.cloud();
  const int scan = ring_of(ref, j);
  const float window = params_.ring_window;
  float best = params_.max_squared_distance;
  std::size_t l = ref.size();
  constexpr float kNoCandidate = -1.0f;  // a block of no candidate is always skipped
  walk_forward(
      reference_, q, j, forward_bound(params_, queries_.size(), ref.size()), scan, window,
      [&](int, int max_ring) { return max_ring > scan ? best : kNoCandidate; },
      [&](std::size_t k, int ring, float d) {
        if (ring > scan && d < best) best = d, l = k;
      });
  walk_backward(
      reference_, q, j, scan, window, [&](int min_ring, int) { return min_ring < scan ? best : kNoCandidate; },
      [&](std::size_t k, int ring, float d) {
        if (ring < scan && d < best) best = d, l = k;
      });
  if (l == ref.size()) return f;
  f.kind = FeatureFactorKind::kLine;
  f.a = ref.points[j];
  f.b = ref.points[l];
  return f;
}

// The plane partners: l, the nearest on j's ring (forward: rings up to j's; backward: from j's), and m, the
// nearest on another ring within the window.
FeatureFactor ScanMatcher::plane(FeatureFactor f, Vec3f q, uint32_t j) const {
  const FeatureCloud& ref = reference_.cloud();
  const int scan = ring_of(ref, j);
  const float window = params_.ring_window;
  float best_l = params_.max_squared_distance, best_m = params_.max_squared_distance;
  std::size_t l = ref.size(), m = ref.size();
  // A block's points compete for l, for m or for either: one of its points can only win below the larger best.
  const auto limit = [&](bool some_l, bool some_m) {
    return some_l && some_m ? std::max(best_l, best_m) : some_l ? best_l : best_m;
  };
  walk_forward(
      reference_, q, j, forward_bound(params_, queries_.size(), ref.size()), scan, window,
      [&](int min_ring, int max_ring) { return limit(min_ring <= scan, max_ring > scan); },
      [&](std::size_t k, int ring, float d) {
        if (ring <= scan && d < best_l) {
          best_l = d, l = k;
        } else if (ring > scan && d < best_m) {
          best_m = d, m = k;
        }
      });
  walk_backward(
      reference_, q, j, scan, window, [&](int min_ring, int max_ring) { return limit(max_ring >= scan, min_ring < scan); },
      [&](std::size_t k, int ring, float d) {
        if (ring >= scan && d < best_l) {
          best_l = d, l = k;
        } else if (ring < scan && d < best_m) {
          best_m = d, m = k;
        }
      });
  if (l == ref.size() || m == ref.size()) return f;
  const Vec3f a = ref.points[j];
  Vec3f n = cross(ref.points[l] - a, ref.points[m] - a);
  const float len = std::sqrt(squared_norm(n));
  if (!(len > 0.0f)) return f;
  n = (1.0f / len) * n;
  f.kind = FeatureFactorKind::kPlane;
  f.a = n;
  f.b = Vec3f{-dot(n, a), 0, 0};
  return f;
}

bool fit_map_line(const Vec3f* points, int n, const MapMatchParams& params, Vec3f& a, Vec3f& b) {
  if (n < 2) return false;
  Vec3d c{0, 0, 0};
  for (int k = 0; k < n; ++k) c = c + cast_v3<double>(points[k]);
  c = (1.0 / n) * c;
  Sym3d C{0, 0, 0, 0, 0, 0};
  for (int k = 0; k < n; ++k) {
    const Vec3d d = cast_v3<double>(points[k]) - c;
    C = C + Sym3d{d.x * d.x, d.x * d.y, d.x * d.z, d.y * d.y, d.y * d.z, d.z * d.z};
  }
  double w[3];
  Mat3<double> V;
  eigen_sym3(C, w, V);
  if (!(w[2] > params.edge_ratio * w[1])) return false;
  const Vec3d u{V.m[2], V.m[5], V.m[8]};
  a = cast_v3<float>(c + double(params.line_half_length) * u);
  b = cast_v3<float>(c - double(params.line_half_length) * u);
  return true;
}

bool fit_map_plane(const Vec3f* points, int n, const MapMatchParams& params, Vec3f& normal, float& d) {
  if (n < 3 || n > kMaxNeighbors) return false;
  // The least-squares solution of A x = -1 (rows: the neighbours) from its normal equations in double:
  // the originals' column-pivoting QR gives the same x, the 3x3 solve costs a tenth of it.
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d q(points[k].x, points[k].y, points[k].z);
    AtA += q * q.transpose();
    Atb -= q;
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) return false;
  const Eigen::Vector3d x = ldlt.solve(Atb);
  const double len = x.norm();
  if (!(len > 0.0) || !std::isfinite(len)) return false;
  const Eigen::Vector3d unit = x / len;
  const double offset = 1.0 / len;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d q(points[k].x, points[k].y, points[k].z);
    if (std::fabs(unit.dot(q) + offset) > params.plane_gate) return false;
  }
  normal = Vec3f{float(unit.x()), float(unit.y()), float(unit.z())};
  d = float(offset);
  return true;
}

CloudNeighbors::CloudNeighbors(std::vector<Vec3f> points, int threads)
    : points_(std::make_unique<std::vector<Vec3f>>(std::move(points))),
      tree_(points_->empty() ? nullptr : std::make_unique<KdTree>(*points_, threads)) {}

int CloudNeighbors::nearest(Vec3f q, int k, float max_squared_distance, Vec3f* points, float* squared_distances) const {
  if (!tree_) return 0;
  uint32_t index[kMaxNeighbors];
  float d2[kMaxNeighbors];
  const int found = tree_->knn(q, std::min(k, kMaxNeighbors), index, d2);
  int kept = 0;
  // The same strict gate as the feature map's: LOAM's "5th neighbour closer than 1 m".
  for (int i = 0; i < found && d2[i] < max_squared_distance; ++i, ++kept) {
    points[i] = (*points_)[index[i]];
    squared_distances[i] = d2[i];
  }
  return kept;
}

MapMatcher::MapMatcher(const std::vector<Vec3f>& queries, const MapNeighbors& map, FeatureFactorKind kind,
                       const MapMatchParams& params, bool reuse_neighbors)
    : queries_(queries),
      map_(map),
      kind_(kind),
      params_(params),
      balls_(reuse_neighbors && map.gathers() ? queries.size() : 0) {
  params_.neighbors = std::clamp(params_.neighbors, 3, kMaxNeighbors);
}

// A map point closer than r to q is closer than r + kMargin to a centre at most kMargin from q; the ball's
// radius is widened beyond the float rounding of the three distances involved.
int MapMatcher::neighbors(std::size_t i, Vec3f q, Vec3f* points, float* squared_distances) const {
  const int k = params_.neighbors;
  if (balls_.empty()) return map_.nearest(q, k, params_.max_squared_distance, points, squared_distances);
  Ball& ball = balls_[i];
  if (!ball.filled || !(squared_distance(q, ball.centre) <= kMargin * kMargin)) {
    const float r = (std::sqrt(params_.max_squared_distance) + kMargin) * (1.0f + 1e-5f);
    // Gathered where the calling thread keeps its buffer, then copied: a ball's vector is sized once rather
    // than grown point by point (3 % of loam's frame went to malloc and free).
    thread_local std::vector<Vec3f> gathered;
    map_.within(q, r * r, gathered);
    ball.points.assign(gathered.begin(), gathered.end());
    ball.centre = q;
    ball.filled = true;
  }
  return mapping::nearest_among(ball.points, q, k, params_.max_squared_distance, points, squared_distances);
}

FeatureFactor MapMatcher::match(std::size_t i, const SweepPose& pose) const {
  FeatureFactor f{queries_[i], 1.0f, FeatureFactorKind::kNone, {0, 0, 0}, {0, 0, 0}};
  const Vec3f q = apply(pose.T, f.point);
  Vec3f near[kMaxNeighbors];
  float d2[kMaxNeighbors];
  const int k = params_.neighbors;
  if (neighbors(i, q, near, d2) < k) return f;
  if (kind_ == FeatureFactorKind::kLine) {
    if (fit_map_line(near, k, params_, f.a, f.b)) f.kind = FeatureFactorKind::kLine;
  } else {
    float d;
    if (fit_map_plane(near, k, params_, f.a, d)) {
      f.kind = FeatureFactorKind::kPlane;
      f.b = Vec3f{d, 0, 0};
    }
  }
  return f;
}

}  // namespace canyon::features
