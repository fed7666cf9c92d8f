#include "benchmarks/mapping/pcl_knn.hpp"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <chrono>

namespace canyon::bench {

namespace {
double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

PclKnnTimes pcl_knn(const std::vector<float>& map_xyz, const std::vector<float>& query_xyz, int k,
                    const std::vector<int>& threads, std::vector<int>& indices, std::vector<float>& squared_distances) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(map_xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < map_xyz.size(); i += 3)
    cloud->push_back(pcl::PointXYZ(map_xyz[i], map_xyz[i + 1], map_xyz[i + 2]));
  std::vector<pcl::PointXYZ> queries;
  for (std::size_t i = 0; i + 2 < query_xyz.size(); i += 3)
    queries.emplace_back(query_xyz[i], query_xyz[i + 1], query_xyz[i + 2]);

  PclKnnTimes times;
  // As loam_velodyne, A-LOAM and F-LOAM: a fresh tree per mapping frame, exact (epsilon 0), sorted results.
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  const auto t0 = std::chrono::steady_clock::now();
  tree.setInputCloud(cloud);
  times.build_ms = ms_since(t0);

  const int n = int(queries.size());
  indices.assign(std::size_t(n) * k, -1);
  squared_distances.assign(std::size_t(n) * k, -1.0f);
  for (const int t : threads) {
    const auto s = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(t)
    {
      // The originals' per-query vectors, reused per thread (nearestKSearch resizes them).
      std::vector<int> idx(k);
      std::vector<float> d2(k);
#pragma omp for schedule(dynamic, 64)
      for (int i = 0; i < n; ++i) {
        const int found = tree.nearestKSearch(queries[i], k, idx, d2);
        for (int j = 0; j < found; ++j) {
          indices[std::size_t(i) * k + j] = idx[j];
          squared_distances[std::size_t(i) * k + j] = d2[j];
        }
      }
    }
    times.query_ms.push_back(ms_since(s));
  }
  return times;
}

}  // namespace canyon::bench
