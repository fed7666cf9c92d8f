#include "core/features/feature_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numeric>
#include <utility>

#include "core/features/leaf_grid.hpp"
#include "core/math/radix_sort.hpp"
#include "core/parallel/host_tasks.hpp"
#include "core/types/error.hpp"

namespace canyon::features {
namespace {

constexpr std::size_t kWindow = 5;  // B.1: ±5 neighbours (curvatureRegion in every variant)

// B.1 in loam_velodyne's order of operations: start from -10 p_i and add the neighbour pairs.
inline float curvature_at(const Vec3f* p, std::size_t i) {
  float dx = -2.0f * kWindow * p[i].x, dy = -2.0f * kWindow * p[i].y, dz = -2.0f * kWindow * p[i].z;
  for (std::size_t j = 1; j <= kWindow; ++j) {
    dx += p[i + j].x + p[i - j].x;
    dy += p[i + j].y + p[i - j].y;
    dz += p[i + j].z + p[i - j].z;
  }
  return dx * dx + dy * dy + dz * dz;
}

float squared_gap(const Vec3f& a, const Vec3f& b) { return squared_norm(a - b); }

void check_input(const ScanLines& lines, const ExtractionParams& params) {
  const std::size_t n = lines.size();
  if (lines.ring.size() != n || lines.s.size() != n)
    throw InputError("scan lines: " + std::to_string(n) + " points but " + std::to_string(lines.ring.size()) +
                     " rings and " + std::to_string(lines.s.size()) + " times");
  if (lines.begin.size() != lines.end.size())
    throw InputError("scan lines: " + std::to_string(lines.begin.size()) + " ring begins but " +
                     std::to_string(lines.end.size()) + " ends");
  for (std::size_t r = 0; r < lines.begin.size(); ++r)
    if (lines.begin[r] > lines.end[r] || lines.end[r] > n)
      throw InputError("scan lines: ring " + std::to_string(r) + " spans [" + std::to_string(lines.begin[r]) + ", " +
                       std::to_string(lines.end[r]) + ") outside the " + std::to_string(n) + " points");
  if (params.regions < 1) throw InputError("feature extraction: regions must be at least 1");
  if (params.sharp < 0 || params.less_sharp < 0 || params.flat < 0 || params.suppression_span < 0)
    throw InputError("feature extraction: negative quota or suppression span");
  if (std::isnan(params.threshold) || std::isnan(params.suppression_gap_sq) || std::isnan(params.less_flat_leaf))
    throw InputError("feature extraction: NaN threshold, suppression gap or less-flat leaf");
}

// Sort keys: the bits of a non-negative float order like its value, so (curvature bits, index) packs into one
// integer whose order is curvature with ties by index, the stable order of loam_velodyne's insertion sort.
inline uint64_t curvature_key(float c, uint32_t i) {
  uint32_t bits;
  std::memcpy(&bits, &c, sizeof bits);
  return uint64_t(bits) << 32 | i;
}
inline uint32_t key_index(uint64_t key) { return uint32_t(key); }
inline float key_curvature(uint64_t key) {
  const uint32_t bits = uint32_t(key >> 32);
  float c;
  std::memcpy(&c, &bits, sizeof c);
  return c;
}


enum Label : uint8_t { kNone = 0, kEdge = 1, kFlat = 2 };

// Candidates ranked by one pass before a region falls back to a heap: above the originals' quotas (20 less-sharp
// edges, 4 flats a region) with room for the points their suppression blocks.
constexpr std::size_t kEdgeLead = 32;
constexpr std::size_t kFlatLead = 8;

// Works ring by ring on ring-relative indices; its buffers are sized by the longest ring and reused.
void reserve(FeatureCloud& cloud, std::size_t n) {
  cloud.points.reserve(n);
  cloud.ring.reserve(n);
  cloud.s.reserve(n);
}

class Extractor {
 public:
  Extractor(const ScanLines& lines, const ExtractionParams& params, FeatureSet& out)
      : lines_(lines), p_(params), out_(out) {}

  // Extracts ring [b, e) into the output; returns the points B.3 masked.
  std::size_t ring(std::size_t b, std::size_t e) {
    less_flat_.clear();
    // loam_velodyne skips rings of 11 points or fewer: their usable span [S, E] has at most one point.
    const std::size_t n = e - b;
    if (n < p_.min_ring_points || n <= 2 * kWindow + 1) return 0;
    b_ = b;
    q_ = lines_.points.data() + b;
    curv_.resize(n);
    rejected_.assign(n, 0);
    picked_.assign(n, 0);
    label_.assign(n, kNone);
    // Usable span [S, E]: the curvature window of every point in it stays inside the ring, so A-LOAM's windows
    // over the concatenated cloud of all rings and loam_velodyne's per-ring windows give the same values here.
    const std::size_t S = kWindow, E = n - kWindow - 1;
    for (std::size_t i = S; i <= E; ++i) curv_[i] = curvature_at(q_, i);
    const std::size_t masked = p_.reject_occluded || p_.reject_parallel ? reject_unreliable(n) : 0;
    if (p_.surfaces_are_the_rest)
      floam_ring(n);
    else
      loam_ring(n, S, E);
    downsample();
    return masked;
  }

 private:
  void push(FeatureCloud& cloud, std::size_t i) const {
    cloud.points.push_back(q_[i]);
    cloud.ring.push_back(float(lines_.ring[b_ + i]));
    cloud.s.push_back(lines_.s[b_ + i]);
  }

  bool blocked(std::size_t i) const { return picked_[i] || rejected_[i]; }

  // B.3 as loam_velodyne's setScanBuffersFor: i runs over [5, n-6) so that the far-side mask i+1..i+6 stays
  // in the ring. Test 2 is skipped after the first (near point next) occlusion branch, and after the other
  // one too unless parallel_after_far_mask (lio-mapping's PrepareRing).
  std::size_t reject_unreliable(std::size_t n) {
    for (std::size_t i = kWindow; i < n - kWindow - 1; ++i) {
      const Vec3f &prev = q_[i - 1], &cur = q_[i], &next = q_[i + 1];
      const float diff_next = squared_gap(next, cur);
      if (p_.reject_occluded && diff_next > 0.1f) {
        const float d1 = std::sqrt(squared_norm(cur)), d2 = std::sqrt(squared_norm(next));
        if (d1 > d2) {
          if (std::sqrt(squared_gap(next, (d2 / d1) * cur)) / d2 < 0.1f) {
            std::fill_n(&rejected_[i - kWindow], kWindow + 1, uint8_t(1));
            continue;
          }
        } else if (std::sqrt(squared_gap(cur, (d1 / d2) * next)) / d1 < 0.1f) {
          std::fill_n(&rejected_[i + 1], kWindow + 1, uint8_t(1));
          if (!p_.parallel_after_far_mask) continue;
        }
      }
      const float dis = squared_norm(cur);
      if (p_.reject_parallel && diff_next > 0.0002f * dis && squared_gap(cur, prev) > 0.0002f * dis) rejected_[i] = 1;
    }
    return std::size_t(std::count(rejected_.begin(), rejected_.end(), 1));
  }

  // B.2 neighbour suppression: mark i, then walk each way while consecutive points are within the gap. The
  // walk never leaves the ring.
  void suppress(std::size_t i) {
    picked_[i] = 1;
    const std::size_t span = std::size_t(p_.suppression_span), n = picked_.size();
    for (std::size_t l = 1; l <= span && i + l < n; ++l) {
      if (squared_gap(q_[i + l], q_[i + l - 1]) > p_.suppression_gap_sq) break;
      picked_[i + l] = 1;
    }
    for (std::size_t l = 1; l <= span && i >= l; ++l) {
      if (squared_gap(q_[i - l], q_[i - l + 1]) > p_.suppression_gap_sq) break;
      picked_[i - l] = 1;
    }
  }

  // Calls take(i) for the points of [lo, hi) that are `eligible`, in the order `first` gives their keys (best
  // first), until take returns false or they run out (none when quota is 0). The first Lead come from a bounded
  // insertion, one pass; only a visit that gets past them heaps the rest, which a region's quota seldom needs.
  template <std::size_t Lead, typename Eligible, typename First, typename Take>
  void in_order(std::size_t lo, std::size_t hi, Eligible eligible, First first, Take take, std::size_t quota) {
    if (quota == 0) return;
    uint64_t lead[Lead];
    std::size_t m = 0;
    bool more = false;  // an eligible point ranks after the lead
    for (std::size_t i = lo; i < hi; ++i) {
      if (!eligible(i)) continue;
      const uint64_t key = curvature_key(curv_[i], uint32_t(i));
      if (m == Lead) {
        more = true;
        if (!first(key, lead[Lead - 1])) continue;
        --m;
      }
      std::size_t at = m++;
      for (; at > 0 && first(key, lead[at - 1]); --at) lead[at] = lead[at - 1];
      lead[at] = key;
    }
    for (std::size_t k = 0; k < m; ++k) {
      if (!take(key_index(lead[k]))) return;
    }
    if (!more) return;
    cand_.clear();
    for (std::size_t i = lo; i < hi; ++i) {
      if (!eligible(i)) continue;
      const uint64_t key = curvature_key(curv_[i], uint32_t(i));
      if (first(lead[Lead - 1], key)) cand_.push_back(key);
    }
    const auto after = [&](uint64_t a, uint64_t b) { return first(b, a); };  // heap top: the first in order
    std::make_heap(cand_.begin(), cand_.end(), after);
    while (!cand_.empty()) {
      std::pop_heap(cand_.begin(), cand_.end(), after);
      const uint32_t i = key_index(cand_.back());
      cand_.pop_back();
      if (!take(i)) return;
    }
  }

  void sort_candidates(std::size_t lo, std::size_t hi) {  // the points [lo, hi), by key (distinct keys)
    cand_.clear();
    for (std::size_t i = lo; i < hi; ++i) cand_.push_back(curvature_key(curv_[i], uint32_t(i)));
    radix_sort(cand_, scratch_, [](uint64_t k) { return k; });
  }

  void loam_ring(std::size_t n, std::size_t S, std::size_t E) {
    const std::size_t regions = std::size_t(p_.regions);
    // A-LOAM skips rings whose span is shorter than the region count; loam_velodyne skips single-point regions.
    // Both come out of the same loops as the split formulas, so they go with them.
    if (p_.split == RegionSplit::kAloam && E - S < regions) return;
    const std::size_t Sa = b_ + S, Ea = b_ + E;  // loam_velodyne computes on indices into the whole cloud
    for (std::size_t j = 0; j < regions; ++j) {
      std::size_t sp, ep1;  // region [sp, ep1), ring-relative
      if (p_.split == RegionSplit::kAloam) {
        sp = S + (E - S) * j / regions;
        ep1 = S + (E - S) * (j + 1) / regions;
      } else {  // kLoam (kFloam never gets here)
        sp = (Sa * (regions - j) + Ea * j) / regions - b_;
        ep1 = (Sa * (regions - 1 - j) + Ea * (j + 1)) / regions - b_;
        if (ep1 <= sp + 1) continue;  // ep <= sp
      }
      if (ep1 <= sp) continue;

      // Edges from the largest curvature down, flats from the smallest up, each taken until its quota is met;
      // keys are unique, so both visit the points in the order of a full sort of the region. A point blocked
      // before the visit starts stays blocked, so it is left out.
      std::size_t edges = 0;
      in_order<kEdgeLead>(
          sp, ep1, [&](std::size_t i) { return !blocked(i) && curv_[i] > p_.threshold; }, std::greater<>(),
          [&](uint32_t i) {
            if (blocked(i)) return true;
            ++edges;
            label_[i] = kEdge;
            if (edges <= std::size_t(p_.sharp)) push(out_.sharp, i);
            push(out_.less_sharp, i);
            suppress(i);
            return edges < std::size_t(p_.less_sharp);
          },
          std::size_t(p_.less_sharp));
      int flats = 0;
      in_order<kFlatLead>(
          sp, ep1, [&](std::size_t i) { return !blocked(i) && curv_[i] < p_.threshold; }, std::less<>(),
          [&](uint32_t i) {
            if (blocked(i)) return true;
            ++flats;
            label_[i] = kFlat;
            push(out_.flat, i);
            if (p_.flat_break_before_mask && flats >= p_.flat) return false;  // A-LOAM: the last flat masks nothing
            suppress(i);
            return flats < p_.flat;
          },
          std::size_t(p_.flat));
      for (std::size_t i = sp; i < ep1; ++i)
        if (label_[i] != kEdge) less_flat_.push_back(uint32_t(i));
    }
  }

  // B.6, as F-LOAM's featureExtraction/featureExtractionFromSector: T = N - 10 curvature values, sectors of
  // L = T / regions, the last ending at T - 1. Each sector suppresses on its own (F-LOAM keeps a fresh
  // picked list per sector).
  void floam_ring(std::size_t n) {
    const std::size_t regions = std::size_t(p_.regions);
    const std::size_t T = n - 2 * kWindow, L = T / regions;
    if (L == 0) return;
    for (std::size_t j = 0; j < regions; ++j) {
      const std::size_t lo = kWindow + L * j;
      // F-LOAM copies the sector with vector(begin + start, begin + end): the sector's end element itself is
      // left out (a half-open copy of a closed range). Kept here: those points are neither edge nor surface.
      const std::size_t hi = j + 1 == regions ? kWindow + T - 1 : kWindow + L * (j + 1) - 1;
      if (hi <= lo) continue;
      sort_candidates(lo, hi);
      std::fill(picked_.begin() + std::ptrdiff_t(lo), picked_.begin() + std::ptrdiff_t(hi), uint8_t(0));

      int edges = 0;
      for (std::size_t k = cand_.size(); k > 0;) {
        const uint64_t key = cand_[--k];
        const uint32_t i = key_index(key);
        if (blocked(i)) continue;
        if (!(key_curvature(key) > p_.threshold)) break;
        // F-LOAM marks the candidate picked before testing the quota, so the first one over the quota is not
        // a surface either.
        picked_[i] = 1;
        if (++edges > p_.less_sharp) break;
        push(out_.sharp, i);
        push(out_.less_sharp, i);
        suppress(i);
      }
      for (const uint64_t key : cand_) {  // surfaces in ascending curvature, F-LOAM's output order
        const uint32_t i = key_index(key);
        if (picked_[i]) continue;
        push(out_.flat, i);
        less_flat_.push_back(i);
      }
    }
  }

  // B.4: a voxel grid over the ring's less-flat points. Leaves are the global cells floor(p / leaf), emitted
  // in PCL VoxelGrid's order (z, then y, then x); each gives the centroid of its points, ring and time.
  void downsample() {
    FeatureCloud& out = out_.less_flat;
    if (!(p_.less_flat_leaf > 0.0f)) {
      for (const uint32_t i : less_flat_) push(out, i);
      return;
    }
    if (less_flat_.empty()) return;
    grid_.begin(p_.less_flat_leaf, "a ring");
    for (const uint32_t i : less_flat_) grid_.add(q_[i], float(lines_.ring[b_ + i]), lines_.s[b_ + i]);
    grid_.emit(out);
  }

  const ScanLines& lines_;
  const ExtractionParams& p_;
  FeatureSet& out_;
  std::size_t b_ = 0;        // the ring's first index in the cloud
  const Vec3f* q_ = nullptr;  // the ring's points
  std::vector<float> curv_;
  std::vector<uint8_t> rejected_, picked_, label_;
  std::vector<uint64_t> cand_, scratch_;
  std::vector<uint32_t> less_flat_;
  LeafGrid grid_;
};

}  // namespace

float curvature(const std::vector<Vec3f>& points, std::size_t i) {
  if (i < kWindow || i + kWindow >= points.size())
    throw InputError("curvature: point " + std::to_string(i) + " has no ±5 neighbours among " +
                     std::to_string(points.size()) + " points");
  return curvature_at(points.data(), i);
}

namespace {

void append(FeatureCloud& to, const FeatureCloud& from) {
  to.points.insert(to.points.end(), from.points.begin(), from.points.end());
  to.ring.insert(to.ring.end(), from.ring.begin(), from.ring.end());
  to.s.insert(to.s.end(), from.s.begin(), from.s.end());
}

// Room for every feature of `points` points on `rings` rings up front: the quotas bound the edges and flats; the
// less-flat points are most of the cloud, and about a fifth of it after a 0.2 m grid.
void reserve(FeatureSet& out, std::size_t points, std::size_t rings, const ExtractionParams& params) {
  const std::size_t regions = rings * std::size_t(params.regions);
  const std::size_t most = params.surfaces_are_the_rest ? points : 0;
  reserve(out.sharp, std::max(std::min(points, regions * std::size_t(params.sharp)), most / 8));
  reserve(out.less_sharp, std::max(std::min(points, regions * std::size_t(params.less_sharp)), most / 8));
  reserve(out.flat, std::max(std::min(points, regions * std::size_t(params.flat)), most));
  reserve(out.less_flat, params.less_flat_leaf > 0.0f ? points / 4 : points);
}

}  // namespace

FeatureSet extract_features(const ScanLines& lines, const ExtractionParams& params, ExtractionReport* report,
                            int threads) {
  check_input(lines, params);
  const std::size_t rings = lines.begin.size();
  if (report) {
    *report = ExtractionReport{};
    for (auto* v : {&report->ring_points, &report->ring_sharp, &report->ring_less_sharp, &report->ring_flat,
                    &report->ring_less_flat})
      v->assign(rings, 0);
  }
  // Rings are independent: contiguous blocks of them are extracted side by side (a few blocks a thread, as
  // rings differ in length), each into its own set, and the sets joined in ring order as one pass would
  // write them.
  const std::size_t blocks = block_count(rings, threads, 1);
  std::vector<FeatureSet> sets(blocks);
  std::vector<std::size_t> masked(blocks, 0);
  run_tasks(blocks, threads, [&](std::size_t k) {
    const Block rb = block(rings, blocks, k);
    FeatureSet& out = sets[k];
    reserve(out, rb.end > rb.begin ? lines.end[rb.end - 1] - lines.begin[rb.begin] : 0, rb.end - rb.begin, params);
    Extractor extractor(lines, params, out);
    for (std::size_t r = rb.begin; r < rb.end; ++r) {
      const std::size_t before[4] = {out.sharp.size(), out.less_sharp.size(), out.flat.size(), out.less_flat.size()};
      masked[k] += extractor.ring(lines.begin[r], lines.end[r]);
      if (report) {
        report->ring_points[r] = lines.end[r] - lines.begin[r];
        report->ring_sharp[r] = out.sharp.size() - before[0];
        report->ring_less_sharp[r] = out.less_sharp.size() - before[1];
        report->ring_flat[r] = out.flat.size() - before[2];
        report->ring_less_flat[r] = out.less_flat.size() - before[3];
      }
    }
  });
  if (report) report->masked = std::accumulate(masked.begin(), masked.end(), std::size_t(0));
  if (blocks == 1) return std::move(sets[0]);
  FeatureSet out;
  reserve(out, lines.size(), rings, params);
  for (const FeatureSet& set : sets) {
    append(out.sharp, set.sharp);
    append(out.less_sharp, set.less_sharp);
    append(out.flat, set.flat);
    append(out.less_flat, set.less_flat);
  }
  return out;
}

}  // namespace canyon::features
