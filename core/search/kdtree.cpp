#include "core/search/kdtree.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <nanoflann.hpp>
#include <numeric>
#include <utility>

#include "core/math/distance.hpp"
#include "core/parallel/host_tasks.hpp"

namespace canyon {
namespace {

struct PointsAdaptor {
  const std::vector<Vec3f>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? pts[i].x : (dim == 1 ? pts[i].y : pts[i].z);
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

// nanoflann's L2 metric with canyon's rounding of the squared distance.
struct CanyonL2 {
  using ElementType = float;
  using DistanceType = float;
  const PointsAdaptor& data;
  explicit CanyonL2(const PointsAdaptor& d) : data(d) {}
  float evalMetric(const float* a, std::size_t b, std::size_t) const {
    return squared_distance(Vec3f{a[0], a[1], a[2]}, data.pts[b]);
  }
  float accum_dist(float a, float b, std::size_t) const { return (a - b) * (a - b); }
};

struct CanyonMetric {
  template <class T, class DataSource>
  struct traits {
    using distance_t = CanyonL2;
  };
};

// k best by (distance, index). worstDist() admits candidates equal to the current worst, so an equal
// distance with a smaller index can still displace it.
class OrderedKnn {
 public:
  using DistanceType = float;
  using IndexType = uint32_t;
  OrderedKnn(int k, uint32_t* idx, float* dist) : k_(k), idx_(idx), dist_(dist) {}
  std::size_t size() const { return count_; }
  bool full() const { return count_ == k_; }
  bool addPoint(float d, uint32_t index) {
    const uint64_t key = rank(d, index);
    if (full() && key >= rank(dist_[k_ - 1], idx_[k_ - 1])) return true;
    int i = full() ? k_ - 1 : count_++;
    while (i > 0 && key < rank(dist_[i - 1], idx_[i - 1])) {
      dist_[i] = dist_[i - 1];
      idx_[i] = idx_[i - 1];
      --i;
    }
    dist_[i] = d;
    idx_[i] = index;
    return true;
  }
  float worstDist() const { return full() ? next_float_up(dist_[k_ - 1]) : limit_; }
  // Only candidates within this squared distance are wanted (nearest-neighbour correspondences).
  void set_limit(float max_squared_distance) { limit_ = next_float_up(max_squared_distance); }

 private:
  // neighbor_before() as one integer comparison: a squared distance is never negative (nor -0) or NaN, and
  // such floats order as their bit patterns do.
  static uint64_t rank(float d, uint32_t index) {
    uint32_t bits;
    std::memcpy(&bits, &d, sizeof(bits));
    return uint64_t(bits) << 32 | index;
  }
  // The next representable float above a non-negative d: nanoflann keeps only candidates strictly below
  // worstDist(), and a candidate exactly at the current worst may still win on index.
  static float next_float_up(float d) {
    uint32_t bits;
    std::memcpy(&bits, &d, sizeof(bits));
    ++bits;
    std::memcpy(&d, &bits, sizeof(bits));
    return d;
  }

  int k_;
  int count_ = 0;
  float limit_ = std::numeric_limits<float>::infinity();
  uint32_t* idx_;
  float* dist_;
};

// OrderedKnn seen from one part of a cut cloud: the part's own indices become the cloud's.
class PartResult {
 public:
  using DistanceType = float;
  using IndexType = uint32_t;
  PartResult(OrderedKnn& result, const uint32_t* cloud_index) : result_(result), cloud_index_(cloud_index) {}
  std::size_t size() const { return result_.size(); }
  bool full() const { return result_.full(); }
  bool addPoint(float d, uint32_t i) { return result_.addPoint(d, cloud_index_[i]); }
  float worstDist() const { return result_.worstDist(); }

 private:
  OrderedKnn& result_;
  const uint32_t* cloud_index_;
};

// Leaves of 10 points; the trees are built by buildIndex(), in parallel, and not already by their constructor.
nanoflann::KDTreeSingleIndexAdaptorParams tree_params() {
  return nanoflann::KDTreeSingleIndexAdaptorParams(10, nanoflann::KDTreeSingleIndexAdaptorFlags::SkipInitialBuildIndex);
}

// Parts of fewer points than this are not worth a tree of their own.
constexpr std::size_t kMinPartPoints = 4096;
constexpr int kMaxParts = 16;

float coordinate(Vec3f p, int axis) { return axis == 0 ? p.x : (axis == 1 ? p.y : p.z); }

// The bounding box of some points.
struct Box {
  float lo[3], hi[3];
  Box() {
    for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<float>::infinity(), hi[a] = -lo[a];
  }
  void add(Vec3f p) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], coordinate(p, a)), hi[a] = std::max(hi[a], coordinate(p, a));
  }
};

}  // namespace

struct KdTree::Part {
  std::vector<Vec3f> own;              // the part's points, when the cloud is cut
  std::vector<uint32_t> cloud_index;   // their indices in the cloud (empty: the part is the whole cloud)
  Box box;                             // of `own`
  PointsAdaptor adaptor;
  nanoflann::KDTreeSingleIndexAdaptor<CanyonL2, PointsAdaptor, 3, uint32_t> tree;
  explicit Part(const std::vector<Vec3f>& pts)
      : adaptor{pts}, tree(3, adaptor, tree_params()) {}
  Part(const std::vector<Vec3f>& cloud, const uint32_t* first, const uint32_t* last)
      : own(cut(cloud, first, last)),
        cloud_index(first, last),
        adaptor{own},
        tree(3, adaptor, tree_params()) {
    for (const Vec3f& p : own) box.add(p);
  }
  static std::vector<Vec3f> cut(const std::vector<Vec3f>& cloud, const uint32_t* first, const uint32_t* last) {
    std::vector<Vec3f> out;
    out.reserve(std::size_t(last - first));
    for (const uint32_t* i = first; i != last; ++i) out.push_back(cloud[*i]);
    return out;
  }
  // A lower bound on the squared distance from q to any point of the part.
  double gap_squared(const float q[3]) const {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double below = double(box.lo[a]) - q[a], above = double(q[a]) - box.hi[a];
      const double gap = std::max({0.0, below, above});
      sum += gap * gap;
    }
    return sum;
  }
};

namespace {

// Cuts [first, last) at the median of its widest axis until `parts` ranges remain; appends their ends.
void cut_at_medians(const std::vector<Vec3f>& points, uint32_t* first, uint32_t* last, int parts,
                    std::vector<uint32_t*>& ends) {
  if (parts == 1) {
    ends.push_back(last);
    return;
  }
  Box box;
  for (const uint32_t* i = first; i != last; ++i) box.add(points[*i]);
  int axis = 0;
  for (int a = 1; a < 3; ++a) {
    if (box.hi[a] - box.lo[a] > box.hi[axis] - box.lo[axis]) axis = a;
  }
  uint32_t* middle = first + (last - first) / 2;
  std::nth_element(first, middle, last,
                   [&](uint32_t a, uint32_t b) { return coordinate(points[a], axis) < coordinate(points[b], axis); });
  cut_at_medians(points, first, middle, parts / 2, ends);
  cut_at_medians(points, middle, last, parts / 2, ends);
}

}  // namespace

KdTree::KdTree(const std::vector<Vec3f>& points, int threads) : points_(points) {
  int parts = 1;
  while (parts * 2 <= std::min(threads, kMaxParts) && points.size() / std::size_t(parts * 2) >= kMinPartPoints) {
    parts *= 2;
  }
  if (parts == 1) {
    parts_.push_back(std::make_unique<Part>(points));
    parts_[0]->tree.buildIndex();
    return;
  }
  std::vector<uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<uint32_t*> ends;
  cut_at_medians(points, order.data(), order.data() + order.size(), parts, ends);
  const uint32_t* first = order.data();
  for (uint32_t* end : ends) {
    parts_.push_back(std::make_unique<Part>(points, first, end));
    first = end;
  }
  run_tasks(parts_.size(), parts, [&](std::size_t p) { parts_[p]->tree.buildIndex(); });
}

KdTree::~KdTree() = default;

// The parts nearest first; a part is skipped once its box lies beyond the current k-th best. The float
// distance of a point differs from the exact one by under 1e-6 relative, so the margin keeps every point
// that could still enter the result.
template <typename Result>
void KdTree::search(Vec3f query, Result& result) const {
  const float q[3] = {query.x, query.y, query.z};
  const nanoflann::SearchParams params(32, 0.0f, false);
  if (parts_.size() == 1) {
    parts_[0]->tree.findNeighbors(result, q, params);
    return;
  }
  std::pair<double, int> order[kMaxParts];
  const int n = int(parts_.size());
  for (int p = 0; p < n; ++p) order[p] = {parts_[std::size_t(p)]->gap_squared(q), p};
  std::sort(order, order + n);
  for (int i = 0; i < n; ++i) {
    if (order[i].first * (1.0 - 1e-6) >= double(result.worstDist())) break;
    const Part& part = *parts_[std::size_t(order[i].second)];
    PartResult r(result, part.cloud_index.data());
    part.tree.findNeighbors(r, q, params);
  }
}

int KdTree::knn(Vec3f query, int k, uint32_t* indices, float* squared_distances) const {
  if (k <= 0 || points_.empty()) return 0;
  OrderedKnn result(k, indices, squared_distances);
  search(query, result);
  return int(result.size());
}

bool KdTree::nearest(Vec3f query, float max_squared_distance, uint32_t& index, float& squared_distance) const {
  if (points_.empty()) return false;
  // Seeding the search with the distance limit prunes every branch beyond it.
  OrderedKnn result(1, &index, &squared_distance);
  result.set_limit(max_squared_distance);
  search(query, result);
  return result.size() == 1 && squared_distance <= max_squared_distance;
}

}  // namespace canyon
