#include "core/mapping/feature_map.hpp"

#include <tsl/robin_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "core/math/voxel_key.hpp"

// Layout. Per class, a leaf (voxel of `leaf` m, keyed as in core/math/voxel_key.hpp) owns one point, the mean
// of what fell in it. The points are stored by coarse cell (m leaves per axis, m*leaf >= radius) in compact
// arrays that a search scans. The mean of floats that share a leaf lies between the least and the greatest of
// them (sums of same-signed terms and the division round monotonically, and leaves never straddle zero), and
// so does its float, which therefore falls in the same leaf: a point's coordinates give its leaf, and its
// leaf gives its cell. No index from leaves to points is needed; an insertion finds a leaf among the few
// points of its cell. For a 0.4 m leaf that straddles a 50 m cube face the mean can cross the face, as cubes
// are not aligned with leaves: the cube is stored per point and recomputed whenever the mean moves.

namespace canyon::mapping {
namespace {

template <typename V>
using KeyMap = tsl::robin_map<uint64_t, V, VoxelKeyHash>;

struct Entry {
  float x, y, z;
  uint32_t cube;  // kCubes: slot in the cube table; kBox: 0
};

// pcl::CropBox's inclusive box of +-box_half around the sensor.
struct Box {
  float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  Box() = default;
  Box(const Eigen::Vector3d& centre, float half) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = float(centre[a] - half);
      hi[a] = float(centre[a] + half);
    }
  }
  bool contains(float x, float y, float z) const {
    return x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1] && z >= lo[2] && z <= hi[2];
  }
};

int32_t floor_div(int32_t a, int32_t m) { return a / m - (a % m < 0 ? 1 : 0); }

struct ClassMap {
  float leaf = 0, inv_leaf = 0;
  int32_t m = 1;  // leaves per cell edge
  KeyMap<std::vector<Entry>> cells;  // a cell's points, kept in the hash itself: two memory accesses away
  std::size_t count = 0;

  // kCubes: every cube that ever held a point of the class, with its point count and whether it is in the
  // window. Per class, so that the two classes can be filled at the same time.
  KeyMap<uint32_t> cube_of;
  std::vector<VoxelCoord> cube_coord;
  std::vector<std::size_t> cube_count;
  std::vector<uint8_t> cube_visible;

  // Cell coordinates of a leaf coordinate, clamped so that a query far outside the key range still works.
  VoxelCoord cell_coord(VoxelCoord l) const {
    const auto c = [&](int32_t v) {
      return floor_div(std::clamp(v, -kVoxelCoordOffset + 1, kVoxelCoordOffset - 1), m);
    };
    return {c(l.x), c(l.y), c(l.z)};
  }
  uint64_t leaf_key(const Entry& e) const { return voxel_key({e.x, e.y, e.z}, inv_leaf); }

  // Deletes every point outside `box`.
  void crop(const Box& box) {
    for (auto it = cells.begin(); it != cells.end();) {
      std::vector<Entry>& entries = it.value();
      const auto kept = std::remove_if(entries.begin(), entries.end(),
                                       [&](const Entry& e) { return !box.contains(e.x, e.y, e.z); });
      count -= std::size_t(entries.end() - kept);
      entries.erase(kept, entries.end());
      it = entries.empty() ? cells.erase(it) : std::next(it);
    }
  }
};

// Every rank triple of [0, 4)^3 ordered by the sum of its ranks (then lexicographically).
constexpr std::array<std::array<uint8_t, 3>, 64> rank_order() {
  std::array<std::array<uint8_t, 3>, 64> t{};
  int n = 0;
  for (int sum = 0; sum <= 9; ++sum)
    for (int x = 0; x < 4; ++x)
      for (int y = 0; y < 4; ++y)
        for (int z = 0; z < 4; ++z)
          if (x + y + z == sum) t[std::size_t(n++)] = {uint8_t(x), uint8_t(y), uint8_t(z)};
  return t;
}
constexpr std::array<std::array<uint8_t, 3>, 64> kRankOrder = rank_order();

// Strict weak order of search results: squared distance, then coordinates. Two map points with equal
// coordinates are interchangeable in the output, so the result depends only on the window's content.
bool before(float da, const Vec3f& a, float db, const Vec3f& b) {
  if (da != db) return da < db;
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// The float distance every search of this file uses.
float squared_gap(float x, float y, float z, Vec3f q) {
  const float dx = x - q.x, dy = y - q.y, dz = z - q.z;
  return dx * dx + dy * dy + dz * dz;
}

// Whether p (at d2 < the gate) enters the sorted k best found so far, `count` of them.
inline bool enters(const Vec3f& p, float d2, int k, int count, const Vec3f* out, const float* out_d2) {
  return count < k || before(d2, p, out_d2[k - 1], out[k - 1]);
}

// Puts p, which enters(), into the k best.
inline void take(const Vec3f& p, float d2, int k, int& count, Vec3f* out, float* out_d2) {
  int i = count < k ? count++ : k - 1;
  for (; i > 0 && before(d2, p, out_d2[i - 1], out[i - 1]); --i) {
    out_d2[i] = out_d2[i - 1];
    out[i] = out[i - 1];
  }
  out_d2[i] = d2;
  out[i] = p;
}

// Offers every visible point of `points` (Entry or Vec3f) closer than sqrt(max_sq) to the k best. Only a point
// no farther than the k-th found so far can enter (a tie enters by its coordinates), so once k are found
// most points are turned away by one comparison.
template <typename Points, typename Visible>
void offer(const Points& points, Vec3f q, int k, float max_sq, int& count, Vec3f* out, float* out_d2,
           const Visible& visible) {
  float limit = count == k ? out_d2[k - 1] : max_sq;
  for (const auto& e : points) {
    const float d2 = squared_gap(e.x, e.y, e.z, q);
    if (!(d2 <= limit) || !(d2 < max_sq)) continue;
    const Vec3f p{e.x, e.y, e.z};
    if (enters(p, d2, k, count, out, out_d2) && visible(e)) {
      take(p, d2, k, count, out, out_d2);
      if (count == k) limit = out_d2[k - 1];
    }
  }
}

}  // namespace

struct FeatureMap::Impl {
  FeatureMapParams params;
  std::array<ClassMap, 2> classes;

  // The window. kCubes: the sensor's cube and, for each offset within half_extent, whether that cube passes.
  bool window_set = false;
  VoxelCoord window_centre{};
  std::vector<uint8_t> window_mask;
  Box window_box;  // kBox

  // floor((p + cube/2) / cube) per axis; in double, as loam_velodyne's (p + 25.0) / 50.0, but with floor where
  // it truncates and then decrements negatives (which differs only on exact negative cube faces).
  VoxelCoord cube_coord_of(double x, double y, double z) const {
    const double half = 0.5 * params.cube;
    return {int32_t(std::floor((x + half) / params.cube)), int32_t(std::floor((y + half) / params.cube)),
            int32_t(std::floor((z + half) / params.cube))};
  }

  bool cube_in_window(VoxelCoord c) const {
    if (!window_set) return false;
    const int* h = params.half_extent;
    const int dx = c.x - window_centre.x, dy = c.y - window_centre.y, dz = c.z - window_centre.z;
    if (std::abs(dx) > h[0] || std::abs(dy) > h[1] || std::abs(dz) > h[2]) return false;
    return window_mask[(std::size_t(dx + h[0]) * (2 * h[1] + 1) + (dy + h[1])) * (2 * h[2] + 1) + (dz + h[2])] != 0;
  }

  // kCubes: the cube slot of a point, created on first use; kBox keeps no cubes.
  uint32_t cube_slot(ClassMap& cm, const Entry& e) const {
    if (params.window == MapWindow::kBox) return 0;
    const VoxelCoord c = cube_coord_of(e.x, e.y, e.z);
    const auto [it, inserted] = cm.cube_of.try_emplace(voxel_key(c), uint32_t(cm.cube_coord.size()));
    if (inserted) {
      cm.cube_coord.push_back(c);
      cm.cube_count.push_back(0);
      cm.cube_visible.push_back(cube_in_window(c) ? 1 : 0);
    }
    return it->second;
  }

  // Cells near q, nearest first, each scanned while it can still hold a point that beats the k-th found so
  // far. The bounds are widened by more than float rounding (in the keys, the cell edges and the squared
  // distance), so no point that the exact order would pick is skipped. The result does not depend on the
  // order the cells are visited in: ties are broken by coordinates.
  template <typename Visible>
  int search(const ClassMap& cm, Vec3f q, int k, float max_sq, Vec3f* out, float* out_d2,
             const Visible& visible) const {
    // Rounding q +- g keeps the order of reals, so every point within g of q lies in cells lo..hi; g exceeds
    // sqrt(max_sq) by more than the rounding in the float distance. As g <= radius * 1.0001 and a cell is
    // at least radius wide, that is at most 4 cells per axis.
    const float g = std::sqrt(max_sq) * 1.0001f;
    const VoxelCoord lo = cm.cell_coord(voxel_coord({q.x - g, q.y - g, q.z - g}, cm.inv_leaf));
    const VoxelCoord hi = cm.cell_coord(voxel_coord({q.x + g, q.y + g, q.z + g}, cm.inv_leaf));
    const int32_t lo_c[3] = {lo.x, lo.y, lo.z}, n[3] = {hi.x - lo.x + 1, hi.y - lo.y + 1, hi.z - lo.z + 1};
    const double w = double(cm.m) * cm.leaf, qc[3] = {q.x, q.y, q.z};
    // Per axis, the cells lo..hi by their lower bound of the squared distance to q, nearest first.
    float gap2[3][4];
    int32_t cell[3][4];
    for (int a = 0; a < 3; ++a) {
      if (n[a] > 4) return 0;  // not reachable, as said above; it guards the arrays
      const double slack = 1e-6 * (std::abs(qc[a]) + w + 1.0);
      for (int i = 0; i < n[a]; ++i) {
        const double c0 = double(lo_c[a] + i) * w, gap = std::max({0.0, c0 - qc[a], qc[a] - (c0 + w)});
        const double bound = std::max(0.0, gap - slack);
        const float b = float(bound * bound);
        int r = i;
        for (; r > 0 && gap2[a][r - 1] > b; --r) {
          gap2[a][r] = gap2[a][r - 1];
          cell[a][r] = cell[a][r - 1];
        }
        gap2[a][r] = b;
        cell[a][r] = lo_c[a] + i;
      }
    }
    // The cells in order of the sum of their ranks on the three axes, which is nearly the order of their
    // bounds; a cell is skipped when its bound exceeds the gate or the k-th distance found so far.
    int count = 0;
    for (const std::array<uint8_t, 3>& r : kRankOrder) {
      if (r[0] >= n[0] || r[1] >= n[1] || r[2] >= n[2]) continue;
      const float bound = gap2[0][r[0]] + gap2[1][r[1]] + gap2[2][r[2]];
      if (bound > (count == k ? out_d2[k - 1] : max_sq) * 1.00001f) continue;
      const auto it = cm.cells.find(voxel_key(VoxelCoord{cell[0][r[0]], cell[1][r[1]], cell[2][r[2]]}));
      if (it == cm.cells.end()) continue;
      offer(it->second, q, k, max_sq, count, out, out_d2, visible);
    }
    return count;
  }

  // Calls f(visible) with the window's test of an entry: the box, or the cubes' flags.
  template <typename F>
  auto with_window(const ClassMap& cm, const F& f) const {
    if (params.window == MapWindow::kBox) return f([&](const Entry& e) { return window_box.contains(e.x, e.y, e.z); });
    const uint8_t* visible = cm.cube_visible.data();
    return f([visible](const Entry& e) { return visible[e.cube] != 0; });
  }

  // Every visible point closer than sqrt(max_sq) to q: the cells lo..hi as search() bounds them.
  template <typename Visible>
  void gather(const ClassMap& cm, Vec3f q, float max_sq, std::vector<Vec3f>& out, const Visible& visible) const {
    const float g = std::sqrt(max_sq) * 1.0001f;
    const VoxelCoord lo = cm.cell_coord(voxel_coord({q.x - g, q.y - g, q.z - g}, cm.inv_leaf));
    const VoxelCoord hi = cm.cell_coord(voxel_coord({q.x + g, q.y + g, q.z + g}, cm.inv_leaf));
    for (int32_t x = lo.x; x <= hi.x; ++x)
      for (int32_t y = lo.y; y <= hi.y; ++y)
        for (int32_t z = lo.z; z <= hi.z; ++z) {
          const auto it = cm.cells.find(voxel_key(VoxelCoord{x, y, z}));
          if (it == cm.cells.end()) continue;
          for (const Entry& e : it->second)
            if (squared_gap(e.x, e.y, e.z, q) < max_sq && visible(e)) out.push_back({e.x, e.y, e.z});
        }
  }
};

FeatureMap::FeatureMap(const FeatureMapParams& params) : impl_(std::make_unique<Impl>()) {
  if (!(params.corner_leaf > 0 && params.surface_leaf > 0 && params.radius > 0 && params.cube > 0 &&
        params.box_half > 0))
    throw std::invalid_argument("FeatureMap: leaf sizes, radius, cube and box_half must be positive");
  for (int h : params.half_extent)
    if (h < 0) throw std::invalid_argument("FeatureMap: half_extent must not be negative");
  impl_->params = params;
  const float leaf[2] = {params.corner_leaf, params.surface_leaf};
  for (int c = 0; c < 2; ++c) {
    ClassMap& cm = impl_->classes[c];
    cm.leaf = leaf[c];
    cm.inv_leaf = 1.0f / leaf[c];  // PCL's VoxelGrid multiplies by the float inverse too
    cm.m = std::max(1, int(std::ceil(double(params.radius) / double(leaf[c]))));
  }
}

FeatureMap::~FeatureMap() = default;
FeatureMap::FeatureMap(FeatureMap&&) noexcept = default;
FeatureMap& FeatureMap::operator=(FeatureMap&&) noexcept = default;

void FeatureMap::insert(FeatureClass cls, const std::vector<Vec3f>& world_points,
                        const Eigen::Isometry3d& T_world_sensor) {
  Impl& m = *impl_;
  ClassMap& cm = m.classes[int(cls)];
  const bool box = m.params.window == MapWindow::kBox;
  const Box crop_box(T_world_sensor.translation(), m.params.box_half);
  if (box) {
    // F-LOAM appends, crops and voxelises; cropping the old points, dropping new points outside the box and
    // then merging is the same, since a leaf's mean of points inside the box is inside it.
    cm.crop(crop_box);
  }

  // New points grouped by cell and leaf, in an order fixed by their values (cell key, leaf key, then
  // coordinates), so that the sums and so the means do not depend on the order of the input. Non-finite and
  // out-of-range points are dropped, as PCL's VoxelGrid drops non-finite ones.
  struct Pending {
    uint64_t cell, leaf;
    uint32_t index;
  };
  std::vector<Pending> order;
  order.reserve(world_points.size());
  for (uint32_t i = 0; i < world_points.size(); ++i) {
    const Vec3f& p = world_points[i];
    const VoxelCoord c = voxel_coord(p, cm.inv_leaf);
    const uint64_t key = voxel_key(c);
    if (key == kInvalidVoxelKey) continue;
    if (box && !crop_box.contains(p.x, p.y, p.z)) continue;
    order.push_back({voxel_key(cm.cell_coord(c)), key, i});
  }
  std::sort(order.begin(), order.end(), [&](const Pending& a, const Pending& b) {
    if (a.cell != b.cell) return a.cell < b.cell;
    if (a.leaf != b.leaf) return a.leaf < b.leaf;
    const Vec3f &p = world_points[a.index], &q = world_points[b.index];
    return std::make_tuple(p.x, p.y, p.z) < std::make_tuple(q.x, q.y, q.z);
  });

  std::vector<uint64_t> old_leaves;  // the leaves of the cell's points before this insertion
  for (std::size_t begin = 0; begin < order.size();) {
    // One cell: only this cell's array changes until the next, so the reference stays valid.
    std::vector<Entry>& entries = cm.cells[order[begin].cell];
    old_leaves.clear();
    for (const Entry& e : entries) old_leaves.push_back(cm.leaf_key(e));
    const uint64_t cell = order[begin].cell;
    for (; begin < order.size() && order[begin].cell == cell;) {
      const uint64_t leaf = order[begin].leaf;
      double sum[3] = {0, 0, 0};
      std::size_t end = begin;
      for (; end < order.size() && order[end].leaf == leaf; ++end) {
        const Vec3f& p = world_points[order[end].index];
        sum[0] += p.x;
        sum[1] += p.y;
        sum[2] += p.z;
      }
      double n = double(end - begin);
      begin = end;

      const std::size_t slot = std::size_t(std::find(old_leaves.begin(), old_leaves.end(), leaf) - old_leaves.begin());
      const bool merge = slot < old_leaves.size();
      if (merge) {
        // PCL's VoxelGrid over the old and new points: the old point weighs as one point.
        const Entry& old = entries[slot];
        sum[0] += old.x;
        sum[1] += old.y;
        sum[2] += old.z;
        n += 1;
      }
      Entry e{float(sum[0] / n), float(sum[1] / n), float(sum[2] / n), 0};
      e.cube = m.cube_slot(cm, e);
      if (!box) ++cm.cube_count[e.cube];
      if (merge) {
        if (!box) --cm.cube_count[entries[slot].cube];
        entries[slot] = e;
      } else {
        entries.push_back(e);
        ++cm.count;
      }
    }
  }
}

void FeatureMap::set_window(const Eigen::Isometry3d& T_world_sensor) {
  Impl& m = *impl_;
  m.window_set = true;
  const Eigen::Vector3d t = T_world_sensor.translation();
  if (m.params.window == MapWindow::kBox) {
    m.window_box = Box(t, m.params.box_half);
    return;
  }
  const int* h = m.params.half_extent;
  m.window_centre = m.cube_coord_of(t.x(), t.y(), t.z());
  m.window_mask.assign(std::size_t(2 * h[0] + 1) * (2 * h[1] + 1) * (2 * h[2] + 1), 1);
  if (m.params.fov_test) {
    // loam_velodyne's law-of-cosines test against the point 10 m up the sensor's vertical axis: the angle at
    // the sensor between up and a corner lies in (30, 150) degrees, i.e. the corner is within +-60 degrees of
    // the sensor's horizontal plane.
    const Eigen::Vector3d up = T_world_sensor * Eigen::Vector3d(0, 0, 10);
    const double half = 0.5 * m.params.cube;
    std::size_t i = 0;
    for (int dx = -h[0]; dx <= h[0]; ++dx)
      for (int dy = -h[1]; dy <= h[1]; ++dy)
        for (int dz = -h[2]; dz <= h[2]; ++dz, ++i) {
          const Eigen::Vector3d centre = m.params.cube * Eigen::Vector3d(m.window_centre.x + dx,
                                                                         m.window_centre.y + dy,
                                                                         m.window_centre.z + dz);
          bool seen = false;
          for (int corner = 0; corner < 8 && !seen; ++corner) {
            const Eigen::Vector3d c =
                centre + half * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
            const double side1 = (c - t).squaredNorm(), side2 = (c - up).squaredNorm();
            const double check1 = 100.0 + side1 - side2 - 10.0 * std::sqrt(3.0) * std::sqrt(side1);
            const double check2 = 100.0 + side1 - side2 + 10.0 * std::sqrt(3.0) * std::sqrt(side1);
            seen = check1 < 0 && check2 > 0;
          }
          m.window_mask[i] = seen ? 1 : 0;
        }
  }
  for (ClassMap& cm : m.classes)
    for (std::size_t s = 0; s < cm.cube_coord.size(); ++s) cm.cube_visible[s] = m.cube_in_window(cm.cube_coord[s]);
}

int FeatureMap::nearest(FeatureClass cls, Vec3f q, int k, float max_squared_distance, Vec3f* points,
                        float* squared_distances) const {
  const Impl& m = *impl_;
  const float r = m.params.radius;
  // The cells are sized for `radius`: a wider gate would miss points.
  if (!(max_squared_distance <= r * r))
    throw std::invalid_argument("FeatureMap::nearest: max_squared_distance exceeds radius^2");
  if (k <= 0 || !m.window_set || max_squared_distance <= 0) return 0;
  const ClassMap& cm = m.classes[int(cls)];
  return m.with_window(cm,
      [&](const auto& visible) { return m.search(cm, q, k, max_squared_distance, points, squared_distances, visible); });
}

void FeatureMap::within(FeatureClass cls, Vec3f q, float max_squared_distance, std::vector<Vec3f>& out) const {
  out.clear();
  const Impl& m = *impl_;
  if (!m.window_set || !(max_squared_distance > 0)) return;
  const ClassMap& cm = m.classes[int(cls)];
  m.with_window(cm, [&](const auto& visible) { m.gather(cm, q, max_squared_distance, out, visible); });
}

int nearest_among(const std::vector<Vec3f>& points, Vec3f q, int k, float max_squared_distance, Vec3f* out,
                  float* squared_distances) {
  int count = 0;
  if (k <= 0) return 0;
  offer(points, q, k, max_squared_distance, count, out, squared_distances, [](const Vec3f&) { return true; });
  return count;
}

std::size_t FeatureMap::window_size(FeatureClass cls) const {
  const Impl& m = *impl_;
  std::size_t n = 0;
  if (m.params.window == MapWindow::kBox) {
    // No per-box counts: one pass over the points (F-LOAM's map is the box after each insert anyway).
    if (!m.window_set) return 0;
    for (const auto& [key, entries] : m.classes[int(cls)].cells)
      for (const Entry& e : entries) n += m.window_box.contains(e.x, e.y, e.z) ? 1 : 0;
    return n;
  }
  const ClassMap& cm = m.classes[int(cls)];
  for (std::size_t s = 0; s < cm.cube_coord.size(); ++s)
    if (cm.cube_visible[s]) n += cm.cube_count[s];
  return n;
}

std::size_t FeatureMap::size(FeatureClass cls) const { return impl_->classes[int(cls)].count; }

std::vector<Vec3f> FeatureMap::points(FeatureClass cls) const {
  const ClassMap& cm = impl_->classes[int(cls)];
  std::vector<std::pair<uint64_t, Vec3f>> keyed;
  keyed.reserve(cm.count);
  for (const auto& [key, entries] : cm.cells)
    for (const Entry& e : entries) keyed.push_back({cm.leaf_key(e), {e.x, e.y, e.z}});
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec3f> out;
  out.reserve(keyed.size());
  for (const auto& kp : keyed) out.push_back(kp.second);
  return out;
}

}  // namespace canyon::mapping
