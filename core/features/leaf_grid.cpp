#include "core/features/leaf_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/math/radix_sort.hpp"
#include "core/math/voxel_key.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr int kCellBits = 21;  // per axis in a packed leaf key: 2^20 leaves each side of the origin

// The bits that hold 0 .. v.
int bit_width(uint64_t v) {
  int n = 0;
  for (; v != 0; v >>= 1) ++n;
  return n;
}

}  // namespace

void LeafGrid::begin(float leaf, const char* what) {
  leaf_ = leaf;
  inv_ = 1.0f / leaf;
  what_ = what;
  runs_.clear();
  order_.clear();
}

void LeafGrid::too_far() const {
  throw InputError("less-flat leaf " + std::to_string(leaf_) + " m is too small for " + what_ +
                   ": a point lies more than 2^20 leaves from the origin");
}

void LeafGrid::add(const Vec3f& q, float ring, float s) {
  // Leaf indices floor(v) offset into [0, 2^21), so that packed keys order like the signed indices.
  const int64_t offset = 1 << (kCellBits - 1), limit = 1 << kCellBits;
  const int64_t kx = floor_to_int(q.x * inv_) + offset, ky = floor_to_int(q.y * inv_) + offset,
                kz = floor_to_int(q.z * inv_) + offset;
  if (!(kx >= 0 && kx < limit && ky >= 0 && ky < limit && kz >= 0 && kz < limit)) too_far();
  const uint64_t c[3] = {uint64_t(kx), uint64_t(ky), uint64_t(kz)};
  const uint64_t key = c[2] << (2 * kCellBits) | c[1] << kCellBits | c[0];
  if (runs_.empty() || order_.back().first != key) {
    if (runs_.empty()) std::copy(c, c + 3, lo_), std::copy(c, c + 3, hi_);
    for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], c[a]), hi_[a] = std::max(hi_[a], c[a]);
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

void LeafGrid::emit_leaf(const uint64_t* first, const uint64_t* last, uint64_t run_mask, FeatureCloud& out) const {
  Run sum;
  for (const uint64_t* e = first; e != last; ++e) {
    const Run& r = runs_[*e & run_mask];
    sum.x += r.x, sum.y += r.y, sum.z += r.z, sum.ring += r.ring, sum.s += r.s, sum.n += r.n;
  }
  const double w = 1.0 / double(sum.n);
  out.points.push_back(Vec3f{float(sum.x * w), float(sum.y * w), float(sum.z * w)});
  out.ring.push_back(float(sum.ring * w));
  out.s.push_back(float(sum.s * w));
}

void LeafGrid::emit(FeatureCloud& out) {
  if (runs_.empty()) return;
  // (z, y, x) relative to the lowest leaf, then the run, in one integer when they fit: the order of the pairs.
  int bits[3];
  for (int a = 0; a < 3; ++a) bits[a] = bit_width(hi_[a] - lo_[a]);
  const int run_bits = bit_width(runs_.size() - 1);
  const bool packed = bits[0] + bits[1] + bits[2] + run_bits <= 64;
  sorted_.resize(order_.size());
  if (packed) {
    const uint64_t mask = (uint64_t(1) << kCellBits) - 1;
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const uint64_t key = order_[k].first;
      const uint64_t rel = ((key >> (2 * kCellBits)) - lo_[2]) << (bits[0] + bits[1]) |
                           ((key >> kCellBits & mask) - lo_[1]) << bits[0] | ((key & mask) - lo_[0]);
      sorted_[k] = rel << run_bits | order_[k].second;
    }
    radix_sort(sorted_, scratch_, [](uint64_t k) { return k; });  // distinct keys: std::sort's order
  } else {
    std::sort(order_.begin(), order_.end());
    for (std::size_t k = 0; k < order_.size(); ++k) sorted_[k] = order_[k].second;
  }
  const uint64_t run_mask = packed ? (uint64_t(1) << run_bits) - 1 : ~uint64_t(0);
  const auto leaf = [&](std::size_t k) { return packed ? sorted_[k] >> run_bits : order_[k].first; };
  for (std::size_t k = 0; k < sorted_.size();) {
    std::size_t m = k + 1;
    while (m < sorted_.size() && leaf(m) == leaf(k)) ++m;
    emit_leaf(sorted_.data() + k, sorted_.data() + m, run_mask, out);
    k = m;
  }
}

}  // namespace canyon::features
