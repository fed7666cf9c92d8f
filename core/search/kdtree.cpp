#include "core/search/kdtree.hpp"

#include <cstring>
#include <limits>
#include <nanoflann.hpp>

#include "core/math/distance.hpp"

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
    if (full() && !neighbor_before(d, index, dist_[k_ - 1], idx_[k_ - 1])) return true;
    int i = full() ? k_ - 1 : count_++;
    while (i > 0 && neighbor_before(d, index, dist_[i - 1], idx_[i - 1])) {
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

}  // namespace

struct KdTree::Index {
  PointsAdaptor adaptor;
  nanoflann::KDTreeSingleIndexAdaptor<CanyonL2, PointsAdaptor, 3, uint32_t> tree;
  explicit Index(const std::vector<Vec3f>& pts)
      : adaptor{pts}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

KdTree::KdTree(const std::vector<Vec3f>& points) : points_(points), index_(std::make_unique<Index>(points)) {}

KdTree::~KdTree() = default;

int KdTree::knn(Vec3f query, int k, uint32_t* indices, float* squared_distances) const {
  if (k <= 0 || points_.empty()) return 0;
  OrderedKnn result(k, indices, squared_distances);
  const float q[3] = {query.x, query.y, query.z};
  index_->tree.findNeighbors(result, q, nanoflann::SearchParams(32, 0.0f, false));
  return int(result.size());
}

bool KdTree::nearest(Vec3f query, float max_squared_distance, uint32_t& index, float& squared_distance) const {
  if (points_.empty()) return false;
  // Seeding the search with the distance limit prunes every branch beyond it.
  OrderedKnn result(1, &index, &squared_distance);
  result.set_limit(max_squared_distance);
  const float q[3] = {query.x, query.y, query.z};
  index_->tree.findNeighbors(result, q, nanoflann::SearchParams(32, 0.0f, false));
  return result.size() == 1 && squared_distance <= max_squared_distance;
}

}  // namespace canyon
