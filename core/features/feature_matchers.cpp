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

// C.1's walks from the nearest point j: forward over (j, forward_end), backward over [backward_begin, j), each
// ending at the first point beyond the ring window (the forward one at the bound at the latest).
struct Walks {
  std::size_t j, forward_end, backward_begin;
  bool forward(std::size_t k) const { return k > j && k < forward_end; }
  bool backward(std::size_t k) const { return k >= backward_begin && k < j; }
  // A point's place in the walks' order: forward from j + 1 up, then backward from j - 1 down.
  std::size_t rank(std::size_t k) const { return k > j ? k - j : (forward_end - j) + (j - k); }
};

Walks walks_from(const ScanReference& ref, std::size_t j, std::size_t bound, int scan, float window) {
  const std::vector<RingIndex::Run>& runs = ref.index().runs();
  const std::size_t r = ref.index().run_of(j);
  Walks w{j, std::max(bound, j + 1), 0};
  for (std::size_t i = r + 1; i < runs.size() && runs[i].begin < w.forward_end; ++i) {
    if (runs[i].ring > scan + window) {
      w.forward_end = runs[i].begin;
      break;
    }
  }
  for (std::size_t i = r; i-- > 0;) {
    if (runs[i].ring < scan - window) {
      w.backward_begin = runs[i].end;
      break;
    }
  }
  return w;
}

// What a walk's point on `ring` competes for (-1: nothing): a line's partner lies on another ring (above j's
// forward, below it backward); a plane's l on j's side of it (0) and m beyond (1).
int competition(FeatureFactorKind kind, bool forward, int ring, int scan) {
  if (kind == FeatureFactorKind::kLine) return (forward ? ring > scan : ring < scan) ? 0 : -1;
  return (forward ? ring <= scan : ring >= scan) ? 0 : 1;
}

// The best of one competition: the least (squared distance, rank), none until a point comes closer than the
// gate (rank 0 ranks before every point: a point exactly at the gate never wins, as in the originals).
struct Best {
  float d;
  std::size_t rank = 0, k = 0;
  void offer(float dk, std::size_t rk, std::size_t index) {
    if (dk < d || (dk == d && rk < rank)) d = dk, rank = rk, k = index;
  }
  bool found() const { return rank != 0; }
};

// The partners of the walks from j: each ring the walks cross is searched for its points near q, and an
// offered point enters the competition it has on the walks, if they reach it.
class Partners {
 public:
  Partners(FeatureFactorKind kind, const ScanReference& ref, const Walks& w, int scan, float gate)
      : kind_(kind), ref_(ref), w_(w), scan_(scan), best_{Best{gate}, Best{gate}} {}

  void find(const RingIndex::Probe& q) {
    // The rings the walks cross and what their points compete for (a bit each).
    struct Crossed {
      int ring;
      unsigned competitions;
    };
    thread_local std::vector<Crossed> crossed;
    crossed.clear();
    unsigned all = 0;
    pieces([&](int ring, int c) {
      all |= 1u << c;
      for (Crossed& x : crossed) {
        if (x.ring == ring) {
          x.competitions |= 1u << c;
          return;
        }
      }
      crossed.push_back({ring, 1u << c});
    });
    if (all != (needed() == 2 ? 3u : 1u)) return;  // a partner has no candidate: no factor
    for (const Crossed& x : crossed) {
      mask_ = x.competitions;
      ring_ = x.ring;
      ref_.index().search(x.ring, q, *this);
    }
  }
  const Best& best(int c) const { return best_[c]; }

  // The ring search's visitor: the bound is the largest best the searched ring's points compete for.
  float bound() const {
    float d = 0.0f;
    for (int c = 0; c < 2; ++c) {
      if (mask_ >> c & 1u) d = std::max(d, best_[c].d);
    }
    return d;
  }
  // Every point a ring search offers lies on the searched ring: its number needs no look-up in the cloud.
  void offer(uint32_t k, float d) {
    const bool forward = w_.forward(k);
    if (!forward && !w_.backward(k)) return;
    const int c = competition(kind_, forward, ring_, scan_);
    if (c >= 0) best_[c].offer(d, w_.rank(k), k);
  }

 private:
  int needed() const { return kind_ == FeatureFactorKind::kLine ? 1 : 2; }
  // visit(ring, competition) for each run that the walks enter and whose points compete.
  template <typename Visit>
  void pieces(const Visit& visit) const {
    const std::vector<RingIndex::Run>& runs = ref_.index().runs();
    const std::size_t r = ref_.index().run_of(w_.j);
    for (std::size_t i = r; i < runs.size() && runs[i].begin < w_.forward_end; ++i) {
      const int c = competition(kind_, true, runs[i].ring, scan_);
      if (c >= 0 && std::max(runs[i].begin, w_.j + 1) < std::min(runs[i].end, w_.forward_end)) visit(runs[i].ring, c);
    }
    for (std::size_t i = r + 1; i-- > 0 && runs[i].end > w_.backward_begin;) {
      const int c = competition(kind_, false, runs[i].ring, scan_);
      if (c >= 0 && std::max(runs[i].begin, w_.backward_begin) < std::min(runs[i].end, w_.j)) visit(runs[i].ring, c);
    }
  }

  FeatureFactorKind kind_;
  const ScanReference& ref_;
  const Walks& w_;
  int scan_;
  Best best_[2];
  unsigned mask_ = 0;
  int ring_ = 0;  // the ring being searched
};

// The line (j, l).
FeatureFactor line_factor(FeatureFactor f, const FeatureCloud& ref, uint32_t j, const Best& l) {
  if (!l.found()) return f;
  f.kind = FeatureFactorKind::kLine;
  f.a = ref.points[j];
  f.b = ref.points[l.k];
  return f;
}

// The plane through j, l and m, as n.x + d = 0.
FeatureFactor plane_factor(FeatureFactor f, const FeatureCloud& ref, uint32_t j, const Best& l, const Best& m) {
  if (!l.found() || !m.found()) return f;
  const Vec3f a = ref.points[j];
  Vec3f n = cross(ref.points[l.k] - a, ref.points[m.k] - a);
  const float len = std::sqrt(squared_norm(n));
  if (!(len > 0.0f)) return f;
  n = (1.0f / len) * n;
  f.kind = FeatureFactorKind::kPlane;
  f.a = n;
  f.b = Vec3f{-dot(n, a), 0, 0};
  return f;
}

}  // namespace

ScanMatcher::ScanMatcher(FeatureFactorKind kind, const FeatureCloud& queries, const ScanReference& reference,
                         const ScanMatchParams& params)
    : kind_(kind), queries_(queries), reference_(reference), params_(params) {}

FeatureFactor ScanMatcher::match(std::size_t i, const SweepPose& pose) const {
  FeatureFactor f = no_factor(queries_, i);
  if (reference_.size() == 0) return f;
  // TransformToStart, then the nearest reference point j within the gate, then its partners on the walks.
  const Vec3f q = apply(interpolate_pose(pose, f.s), f.point);
  uint32_t j;
  float dj;
  const RingIndex::Probe probe = RingIndex::probe(q);
  if (!reference_.index().nearest(probe, params_.max_squared_distance, j, dj)) return f;
  const int scan = ring_of(reference_.cloud(), j);
  const Walks w = walks_from(reference_, j, forward_bound(params_, queries_.size(), reference_.size()), scan,
                             params_.ring_window);
  Partners partners(kind_, reference_, w, scan, params_.max_squared_distance);
  partners.find(probe);
  const FeatureCloud& ref = reference_.cloud();
  return kind_ == FeatureFactorKind::kLine ? line_factor(f, ref, j, partners.best(0))
                                           : plane_factor(f, ref, j, partners.best(0), partners.best(1));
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
