#include "core/features/leaf_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr int kCellBits = 21;  // per axis in a packed leaf key: 2^20 leaves each side of the origin

}  // namespace

void LeafGrid::begin(float leaf, const char* what) {
  leaf_ = leaf;
  inv_ = 1.0f / leaf;
  what_ = what;
  runs_.clear();
  order_.clear();
}

// A leaf index floor(v) offset into [0, 2^21), so that packed keys order like the signed indices.
uint64_t LeafGrid::cell(float v) const {
  const float k = std::floor(v) + float(1 << (kCellBits - 1));
  if (!(k >= 0.0f && k < float(1 << kCellBits)))
    throw InputError("less-flat leaf " + std::to_string(leaf_) + " m is too small for " + what_ +
                     ": a point lies more than 2^20 leaves from the origin");
  return uint64_t(k);
}

void LeafGrid::add(const Vec3f& q, float ring, float s) {
  const uint64_t key = cell(q.z * inv_) << (2 * kCellBits) | cell(q.y * inv_) << kCellBits | cell(q.x * inv_);
  if (runs_.empty() || order_.back().first != key) {
    order_.emplace_back(key, uint32_t(runs_.size()));
    runs_.push_back(Run{});
  }
  Run& r = runs_.back();
  r.x += q.x;
  r.y += q.y;
  r.z += q.z;
  r.ring += ring;
  r.s += s;
  ++r.n;
}

void LeafGrid::emit(FeatureCloud& out) {
  std::sort(order_.begin(), order_.end());
  for (std::size_t k = 0; k < order_.size();) {
    Run sum;
    std::size_t m = k;
    for (; m < order_.size() && order_[m].first == order_[k].first; ++m) {
      const Run& r = runs_[order_[m].second];
      sum.x += r.x, sum.y += r.y, sum.z += r.z, sum.ring += r.ring, sum.s += r.s, sum.n += r.n;
    }
    const double w = 1.0 / double(sum.n);
    out.points.push_back(Vec3f{float(sum.x * w), float(sum.y * w), float(sum.z * w)});
    out.ring.push_back(float(sum.ring * w));
    out.s.push_back(float(sum.s * w));
    k = m;
  }
}

}  // namespace canyon::features
