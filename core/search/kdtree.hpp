#pragma once
// Exact nearest neighbours through nanoflann (Debian's libnanoflann-dev). Distances come from
// core/math/distance.hpp and ties are broken by index, so the CUDA backend's brute-force search returns
// the very same neighbour lists.
//
// nanoflann builds a tree on one thread. Given several, a large cloud is cut at medians into parts, one
// nanoflann tree each, built in parallel; a search visits the parts nearest first and skips every part whose
// box lies beyond the k-th best so far. The answers are those of one tree over the whole cloud.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/math/vec.hpp"

namespace canyon {

class KdTree {
 public:
  // Keeps a reference to `points`: they must outlive the tree and not move. `threads` bounds how many
  // parts are built at once.
  explicit KdTree(const std::vector<Vec3f>& points, int threads = 1);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  // The k nearest points (k <= size()), nearest first; returns how many were found.
  int knn(Vec3f query, int k, uint32_t* indices, float* squared_distances) const;
  // The nearest point within sqrt(max_squared_distance); false when there is none.
  bool nearest(Vec3f query, float max_squared_distance, uint32_t& index, float& squared_distance) const;
  std::size_t size() const { return points_.size(); }

 private:
  struct Part;
  template <typename Result>
  void search(Vec3f query, Result& result) const;
  const std::vector<Vec3f>& points_;
  std::vector<std::unique_ptr<Part>> parts_;
};

}  // namespace canyon
