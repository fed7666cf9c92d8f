#include "core/features/ring_index.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/math/radix_sort.hpp"
#include "core/parallel/host_tasks.hpp"
#include "core/types/error.hpp"

namespace canyon::features {

double RingIndex::tangent(Vec3f p) {
  const double xy = std::sqrt(double(p.x) * p.x + double(p.y) * p.y);
  if (xy > 0.0) return double(p.z) / xy;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return p.z > 0.0f ? kInf : p.z < 0.0f ? -kInf : 0.0;
}

RingIndex::RingIndex(const FeatureCloud& cloud, int threads) {
  const std::size_t n = cloud.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3f& p = cloud.points[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(cloud.ring[k]))
      throw InputError("scan reference: point " + std::to_string(k) + " has a non-finite coordinate or ring");
  }
  // The runs of equal rings (a ring-ordered cloud has one a ring), the ring numbers they hold, then every
  // point to its ring in index order.
  run_of_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int ring = int(cloud.ring[k]);
    if (runs_.empty() || ring != runs_.back().ring) runs_.push_back(Run{k, k, ring});
    runs_.back().end = k + 1;
    run_of_[k] = uint32_t(runs_.size() - 1);
  }
  std::vector<int> numbers;
  for (const Run& run : runs_) numbers.push_back(run.ring);
  std::sort(numbers.begin(), numbers.end());
  numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
  std::vector<uint32_t> slot(runs_.size()), count(numbers.size(), 0);
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    slot[i] = uint32_t(std::lower_bound(numbers.begin(), numbers.end(), runs_[i].ring) - numbers.begin());
    count[slot[i]] += uint32_t(runs_[i].end - runs_[i].begin);
  }
  rings_.resize(numbers.size());
  uint32_t offset = 0;
  for (std::size_t r = 0; r < numbers.size(); ++r) {
    rings_[r] = Ring{numbers[r], offset, offset + count[r], 0.0, 0.0, 0.0, 0.0, uint32_t(r * (kBuckets + 1))};
    offset += count[r];
  }
  index_.resize(n);
  std::vector<uint32_t> next(numbers.size());
  for (std::size_t r = 0; r < numbers.size(); ++r) next[r] = rings_[r].begin;
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    for (std::size_t k = runs_[i].begin; k < runs_[i].end; ++k) index_[next[slot[i]]++] = uint32_t(k);
  }

  // Each ring by (azimuth, index), on its own.
  points_.resize(n);
  azimuth_.resize(n);
  buckets_.resize(rings_.size() * (kBuckets + 1));
  run_tasks(rings_.size(), threads, [&](std::size_t r) {
    // The ring's fields are read and written once: neighbouring rings share cache lines, and a loop that kept
    // them in rings_ made every point wait for the other core (building on 2 threads took longer than on 1).
    Ring& ring = rings_[r];
    const uint32_t begin = ring.begin, end = ring.end, size = end - begin;
    // (azimuth key, index) as one integer: the key is a non-negative float, whose bits order like it.
    std::vector<uint64_t> order;
    order.reserve(size);
    for (uint32_t i = begin; i < end; ++i) {
      const Vec3f& p = cloud.points[index_[i]];
      const float key = pseudo_azimuth(p.x, p.y);
      uint32_t bits;
      std::memcpy(&bits, &key, sizeof bits);
      order.push_back(uint64_t(bits) << 32 | index_[i]);
    }
    // By the azimuth bits, stably: the points arrive in index order, so ties stay in it.
    thread_local std::vector<uint64_t> scratch;
    radix_sort(order, scratch, [](uint64_t k) { return k >> 32; });
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double tan_lo = kInf, tan_hi = -kInf;
    bool origin = false;  // a point with no elevation: its ring's band is everything
    for (uint32_t i = begin; i < end; ++i) {
      const uint32_t k = uint32_t(order[i - begin]), bits = uint32_t(order[i - begin] >> 32);
      const Vec3f& p = cloud.points[k];
      points_[i] = p;
      std::memcpy(&azimuth_[i], &bits, sizeof bits);
      index_[i] = k;
      origin = origin || (p.x == 0.0f && p.y == 0.0f && p.z == 0.0f);
      const double t = tangent(p);
      tan_lo = std::min(tan_lo, t);
      tan_hi = std::max(tan_hi, t);
    }
    if (origin) tan_lo = -kInf, tan_hi = kInf;
    // Bucket b holds the keys in [4 b / kBuckets, 4 (b + 1) / kBuckets); the last also the key 4.
    uint32_t* table = buckets_.data() + ring.buckets;
    const float* keys = azimuth_.data() + begin;
    uint32_t at = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      while (at < size && std::min(std::size_t(keys[at] * (kBuckets / 4.0f)), kBuckets - 1) < b) ++at;
      table[b] = at;
    }
    table[kBuckets] = size;
    ring.tan_lo = tan_lo;
    ring.tan_hi = tan_hi;
    ring.scale_lo = 1.0 / (1.0 + tan_lo * tan_lo);
    ring.scale_hi = 1.0 / (1.0 + tan_hi * tan_hi);
  });
  // Ring numbers to their rings by a table where the numbers span a few thousand (a sensor's: dozens).
  if (!rings_.empty() && int64_t(rings_.back().ring) - rings_.front().ring < kMaxRingTable) {
    ring_base_ = rings_.front().ring;
    ring_slot_.assign(std::size_t(rings_.back().ring - ring_base_ + 1), -1);
    for (std::size_t r = 0; r < rings_.size(); ++r) ring_slot_[std::size_t(rings_[r].ring - ring_base_)] = int32_t(r);
  }
  bands_in_order_ = true;
  for (std::size_t r = 1; r < rings_.size(); ++r) {
    bands_in_order_ = bands_in_order_ && rings_[r].tan_lo >= rings_[r - 1].tan_lo &&
                      rings_[r].tan_hi >= rings_[r - 1].tan_hi;
  }
}

const RingIndex::Ring* RingIndex::find(int ring) const {
  if (!ring_slot_.empty()) {
    const int64_t at = int64_t(ring) - ring_base_;
    if (at < 0 || at >= int64_t(ring_slot_.size()) || ring_slot_[std::size_t(at)] < 0) return nullptr;
    return &rings_[std::size_t(ring_slot_[std::size_t(at)])];
  }
  const auto it = std::lower_bound(rings_.begin(), rings_.end(), ring, [](const Ring& r, int v) { return r.ring < v; });
  return it != rings_.end() && it->ring == ring ? &*it : nullptr;
}

bool RingIndex::nearest(const Probe& q, float max_squared_distance, uint32_t& index, float& squared_distance) const {
  struct Nearest {
    float d;
    uint32_t k = std::numeric_limits<uint32_t>::max();
    float bound() const { return d; }
    void offer(uint32_t i, float di) {
      if (di < d || (di == d && i < k)) d = di, k = i;
    }
  } best{max_squared_distance};
  if (rings_.empty()) return false;
  const auto beyond = [&](double bound) { return bound > double(best.d) * (1.0 + 1e-5); };
  if (bands_in_order_) {
    // The bands climb with the ring number, so their bounds fall to the rings about q's tangent and rise
    // beyond: from the first ring whose band reaches up to q, each way until a band lies beyond the best.
    const auto above = std::lower_bound(rings_.begin(), rings_.end(), q.tan,
                                        [](const Ring& r, double t) { return r.tan_hi < t; });
    const std::size_t split = std::size_t(above - rings_.begin());
    for (std::size_t r = split; r < rings_.size(); ++r) {
      if (beyond(band_bound(rings_[r], q))) break;
      walk(rings_[r], q, best);
    }
    for (std::size_t r = split; r-- > 0;) {
      if (beyond(band_bound(rings_[r], q))) break;
      walk(rings_[r], q, best);
    }
  } else {
    // The ring whose band lies nearest first, for a small bound early; then every other ring within it.
    thread_local std::vector<double> bounds;  // a scan's rings: a few dozen
    bounds.resize(rings_.size());
    std::size_t first = 0;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      bounds[r] = band_bound(rings_[r], q);
      if (bounds[r] < least) least = bounds[r], first = r;
    }
    // Outward from it by ring number: near bands first, while the best falls.
    const auto visit = [&](std::size_t r) {
      if (!beyond(bounds[r])) walk(rings_[r], q, best);
    };
    walk(rings_[first], q, best);
    for (std::size_t step = 1; step < rings_.size(); ++step) {
      if (first >= step) visit(first - step);
      if (first + step < rings_.size()) visit(first + step);
    }
  }
  if (best.k == std::numeric_limits<uint32_t>::max()) return false;
  index = best.k;
  squared_distance = best.d;
  return true;
}

}  // namespace canyon::features
