#pragma once
// The originals' scan-to-map search: a pcl::KdTreeFLANN<pcl::PointXYZ> built over the sub-map, then
// nearestKSearch for every query. Only plain vectors cross this header, since pcl_knn.cpp is compiled at
// PCL's ISA and canyon's side at its own (Eigen aligns differently under AVX2).
#include <vector>

namespace canyon::bench {

struct PclKnnTimes {
  double build_ms = 0;                // setInputCloud (copy into PCL's cloud excluded)
  std::vector<double> query_ms;       // one per thread count asked for
};

// Builds the tree over map_xyz (x y z triples) and queries each of query_xyz's points for its k nearest,
// once per entry of `threads` (an OpenMP parallel for); fills indices (into the map) and squared distances,
// k per query, from the last run (-1 / -1.0f where fewer than k were found).
PclKnnTimes pcl_knn(const std::vector<float>& map_xyz, const std::vector<float>& query_xyz, int k,
                    const std::vector<int>& threads, std::vector<int>& indices, std::vector<float>& squared_distances);

}  // namespace canyon::bench
