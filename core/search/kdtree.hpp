#pragma once
// Exact nearest neighbours through nanoflann (Debian's libnanoflann-dev). Distances come from
// core/math/distance.hpp and ties are broken by index, so the CUDA backend's brute-force search returns
// the very same neighbour lists.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/math/vec.hpp"

namespace canyon {

class KdTree {
 public:
  // Keeps a reference to `points`: they must outlive the tree and not move.
  explicit KdTree(const std::vector<Vec3f>& points);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  // The k nearest points (k <= size()), nearest first; returns how many were found.
  int knn(Vec3f query, int k, uint32_t* indices, float* squared_distances) const;
  // The nearest point within sqrt(max_squared_distance); false when there is none.
  bool nearest(Vec3f query, float max_squared_distance, uint32_t& index, float& squared_distance) const;
  std::size_t size() const { return points_.size(); }

 private:
  struct Index;
  const std::vector<Vec3f>& points_;
  std::unique_ptr<Index> index_;
};

}  // namespace canyon
