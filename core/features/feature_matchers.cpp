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

}  // namespace

ScanReference::ScanReference(FeatureCloud cloud, int threads)
    : cloud_(std::make_unique<FeatureCloud>(std::move(cloud))),
      tree_(cloud_->empty() ? nullptr : std::make_unique<KdTree>(cloud_->points, threads)) {}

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

FeatureFactor ScanMatcher::line(FeatureFactor f, Vec3f q, uint32_t j) const {
  const FeatureCloud& ref = reference_.cloud();
  const int scan = ring_of(ref, j);
  float best = params_.max_squared_distance;
  std::size_t l = ref.size();
  const std::size_t bound = forward_bound(params_, queries_.size(), ref.size());
  for (std::size_t k = std::size_t(j) + 1; k < bound; ++k) {
    if (ring_of(ref, k) > scan + params_.ring_window) break;
    const float d = squared_distance(ref.points[k], q);
    if (ring_of(ref, k) > scan && d < best) best = d, l = k;
  }
  for (std::size_t k = j; k-- > 0;) {
    if (ring_of(ref, k) < scan - params_.ring_window) break;
    const float d = squared_distance(ref.points[k], q);
    if (ring_of(ref, k) < scan && d < best) best = d, l = k;
  }
  if (l == ref.size()) return f;
  f.kind = FeatureFactorKind::kLine;
  f.a = ref.points[j];
  f.b = ref.points[l];
  return f;
}

FeatureFactor ScanMatcher::plane(FeatureFactor f, Vec3f q, uint32_t j) const {
  const FeatureCloud& ref = reference_.cloud();
  const int scan = ring_of(ref, j);
  float best_l = params_.max_squared_distance, best_m = params_.max_squared_distance;
  std::size_t l = ref.size(), m = ref.size();
  const std::size_t bound = forward_bound(params_, queries_.size(), ref.size());
  for (std::size_t k = std::size_t(j) + 1; k < bound; ++k) {
    const int ring = ring_of(ref, k);
    if (ring > scan + params_.ring_window) break;
    const float d = squared_distance(ref.points[k], q);
    if (ring <= scan && d < best_l) {
      best_l = d, l = k;
    } else if (ring > scan && d < best_m) {
      best_m = d, m = k;
    }
  }
  for (std::size_t k = j; k-- > 0;) {
    const int ring = ring_of(ref, k);
    if (ring < scan - params_.ring_window) break;
    const float d = squared_distance(ref.points[k], q);
    if (ring >= scan && d < best_l) {
      best_l = d, l = k;
    } else if (ring < scan && d < best_m) {
      best_m = d, m = k;
    }
  }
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
                       const MapMatchParams& params)
    : queries_(queries), map_(map), kind_(kind), params_(params) {
  params_.neighbors = std::clamp(params_.neighbors, 3, kMaxNeighbors);
}

FeatureFactor MapMatcher::match(std::size_t i, const SweepPose& pose) const {
  FeatureFactor f{queries_[i], 1.0f, FeatureFactorKind::kNone, {0, 0, 0}, {0, 0, 0}};
  const Vec3f q = apply(pose.T, f.point);
  Vec3f neighbors[kMaxNeighbors];
  float d2[kMaxNeighbors];
  const int k = params_.neighbors;
  if (map_.nearest(q, k, params_.max_squared_distance, neighbors, d2) < k) return f;
  if (kind_ == FeatureFactorKind::kLine) {
    if (fit_map_line(neighbors, k, params_, f.a, f.b)) f.kind = FeatureFactorKind::kLine;
  } else {
    float d;
    if (fit_map_plane(neighbors, k, params_, f.a, d)) {
      f.kind = FeatureFactorKind::kPlane;
      f.b = Vec3f{d, 0, 0};
    }
  }
  return f;
}

}  // namespace canyon::features
