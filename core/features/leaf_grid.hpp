#pragma once
// B.4's less-flat downsampling for every extractor: PCL's VoxelGrid over one ring's points. Leaves are the
// global cells floor(p / leaf), emitted in VoxelGrid's order (z, then y, then x), each the centroid of its
// points, rings and times. Consecutive points of a ring mostly share a leaf, so runs are summed first and
// then merged per leaf. The buffers are kept from ring to ring.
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
  uint64_t cell(float v) const;

  float leaf_ = 0.0f, inv_ = 0.0f;
  const char* what_ = "";
  std::vector<Run> runs_;
  std::vector<std::pair<uint64_t, uint32_t>> order_;  // (packed leaf, run): runs in input order within a leaf
};

}  // namespace canyon::features
