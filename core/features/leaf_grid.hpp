#pragma once
// B.4's less-flat downsampling for every extractor: PCL's VoxelGrid over one ring's points. Leaves are the
// global cells floor(p / leaf), emitted in VoxelGrid's order (z, then y, then x), each the centroid of its
// points, rings and times. Consecutive points of a ring mostly share a leaf, so runs are summed first and
// then merged per leaf: radix-sorted by (leaf, run) as one integer, the leaf relative to the ring's lowest one (a
// ring spans a few hundred leaves a side, so the two fit in 64 bits; a pair sort where they do not). The
// buffers are kept from ring to ring.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/features/feature_extraction.hpp"

namespace canyon::features {

class LeafGrid {
 public:
  // Starts a ring; InputError from add() names `what` when a point lies beyond 2^20 leaves of the origin.
  void begin(float leaf, const char* what);
  void add(const Vec3f& p, float ring, float s);
  // Appends the centroids to out.
  void emit(FeatureCloud& out);

 private:
  struct Run {
    double x = 0, y = 0, z = 0, ring = 0, s = 0;
    std::size_t n = 0;
  };
  [[noreturn]] [[gnu::cold]] [[gnu::noinline]] void too_far() const;  // the InputError of add()
  // Appends the centroid of the runs [first, last) of sorted_ (one leaf's).
  void emit_leaf(const uint64_t* first, const uint64_t* last, uint64_t run_mask, FeatureCloud& out) const;

  float leaf_ = 0.0f, inv_ = 0.0f;
  const char* what_ = "";
  std::vector<Run> runs_;
  std::vector<std::pair<uint64_t, uint32_t>> order_;  // (packed leaf, run): runs in input order within a leaf
  uint64_t lo_[3] = {}, hi_[3] = {};  // the ring's lowest and highest leaf index per axis (x, y, z)
  std::vector<uint64_t> sorted_;      // order_ as one integer each, sorted (see emit)
  std::vector<uint64_t> scratch_;     // the radix sort's
};

}  // namespace canyon::features
