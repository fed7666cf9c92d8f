#include "tools/bench/consistency.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "tools/backends/backend_factory.hpp"
#include "core/eval/statistics.hpp"
#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"
#include "core/search/kdtree.hpp"

namespace canyon::bench {
namespace {

std::vector<Vec3f> filtered_points(Backend& backend, const PointCloud& scan, const DownsampleParams& params) {
  return backend.download(*backend.downsample(*backend.upload(scan), params)).points;
}

double median_nearest_distance(const std::vector<Vec3f>& source, const Eigen::Isometry3d& T_target_source,
                               const KdTree& target) {
  std::vector<double> distances(source.size());
  const Eigen::Matrix3d R = T_target_source.linear();
  const Eigen::Vector3d t = T_target_source.translation();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector3d p = R * Eigen::Vector3d(source[i].x, source[i].y, source[i].z) + t;
    uint32_t index = 0;
    float squared = 0.0f;
    target.nearest(v3(float(p.x()), float(p.y()), float(p.z())), std::numeric_limits<float>::max(), index, squared);
    distances[i] = std::sqrt(double(squared));
  }
  return eval::median(distances);
}

}  // namespace

ConsistencyScore consistency_score(const Sequence& sequence, const Trajectory& estimate, float min_range,
                                   float max_range) {
  if (estimate.size() < 2) throw InputError("the consistency score needs at least two frames");
  const auto backend = make_backend(BackendKind::kCpu);
  const DownsampleParams source_params{kConsistencyLeaf, min_range, max_range};
  const DownsampleParams target_params{0.0f, min_range, max_range};
  ConsistencyScore score;
  PointCloud previous = sequence.read(0);
  for (std::size_t k = 0; k + 1 < estimate.size(); ++k) {
    const PointCloud next = sequence.read(k + 1);
    const std::vector<Vec3f> target_points = filtered_points(*backend, previous, target_params);
    const std::vector<Vec3f> source_points = filtered_points(*backend, next, source_params);
    if (target_points.empty() || source_points.empty()) {
      throw InputError(sequence.frame_name(target_points.empty() ? k : k + 1) + ": no point within range");
    }
    const KdTree tree(target_points);
    const Eigen::Isometry3d T_k_next = estimate.poses[k].inverse() * estimate.poses[k + 1];
    score.per_pair.push_back(median_nearest_distance(source_points, T_k_next, tree));
    previous = next;
  }
  score.mean = eval::mean(score.per_pair);
  return score;
}

}  // namespace canyon::bench
