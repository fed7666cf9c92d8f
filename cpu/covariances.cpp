#include "cpu/covariances.hpp"

#include <string>
#include <vector>

#include "core/types/error.hpp"

namespace canyon::cpu {

void estimate_covariances(PointCloud& cloud, const KdTree& tree, const CovarianceParams& params, int threads) {
  const int k = params.k;
  if (k < 3) throw InputError("covariance estimation needs k >= 3 neighbours, got " + std::to_string(k));
  if (cloud.size() < std::size_t(k)) {
    throw InputError("covariance estimation needs at least k = " + std::to_string(k) + " points, the cloud has " +
                     std::to_string(cloud.size()));
  }
  cloud.covariances.resize(cloud.size());
  const int64_t n = int64_t(cloud.size());
#pragma omp parallel num_threads(threads)
  {
    // Each OpenMP thread keeps its neighbour lists from call to call.
    thread_local std::vector<uint32_t> idx;
    thread_local std::vector<float> dist;
    idx.resize(k);
    dist.resize(k);
#pragma omp for schedule(static)
    for (int64_t i = 0; i < n; ++i) {
      const Vec3f q = cloud.points[i];
      tree.knn(q, k, idx.data(), dist.data());
      cloud.covariances[i] = covariance_from_neighbors(
          q, k, [&](int j) { return cloud.points[idx[j]]; }, params.regularization);
    }
  }
}

}  // namespace canyon::cpu
