#include "tests/sim/sim_test_support.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/se3.hpp"
#include "tools/sim/mesh_builder.hpp"

namespace canyon::sim::test {
namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

Eigen::Isometry3d ConstantVelocityEgo::pose(double t) const {
  Vector6d xi;
  xi << t * omega_, t * velocity_;
  return se3_exp(xi) * start_;
}

StaticScene room_scene(double h, PointLabel label) {
  StaticScene scene;
  StaticMesh& m = scene.mesh(label);
  const auto v = [&](int i) { return Eigen::Vector3d((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h); };
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) add_quad(m, v(f[0]), v(f[1]), v(f[2]), v(f[3]), 0.5f);
  return scene;
}

SurfaceDistance::SurfaceDistance(const StaticScene& scene, double cell) : cell_(cell) {
  for (const StaticMesh& mesh : scene.meshes) {
    for (const auto& t : mesh.triangles) {
      const Triangle tri{mesh.vertices[t[0]].cast<double>(), mesh.vertices[t[1]].cast<double>(),
                         mesh.vertices[t[2]].cast<double>()};
      const Eigen::Vector3d lo = tri.a.cwiseMin(tri.b).cwiseMin(tri.c), hi = tri.a.cwiseMax(tri.b).cwiseMax(tri.c);
      const uint32_t index = uint32_t(triangles_.size());
      triangles_.push_back(tri);
      for (int64_t x = int64_t(std::floor(lo.x() / cell)); x <= int64_t(std::floor(hi.x() / cell)); ++x)
        for (int64_t y = int64_t(std::floor(lo.y() / cell)); y <= int64_t(std::floor(hi.y() / cell)); ++y)
          for (int64_t z = int64_t(std::floor(lo.z() / cell)); z <= int64_t(std::floor(hi.z() / cell)); ++z)
            cells_.push_back({key(x, y, z), index});
    }
  }
  std::sort(cells_.begin(), cells_.end());
}

double SurfaceDistance::operator()(const Eigen::Vector3d& p, double limit) const {
  double best = limit;
  const Eigen::Vector3d lo = (p.array() - limit).matrix() / cell_, hi = (p.array() + limit).matrix() / cell_;
  for (int64_t x = int64_t(std::floor(lo.x())); x <= int64_t(std::floor(hi.x())); ++x)
    for (int64_t y = int64_t(std::floor(lo.y())); y <= int64_t(std::floor(hi.y())); ++y)
      for (int64_t z = int64_t(std::floor(lo.z())); z <= int64_t(std::floor(hi.z())); ++z) {
        const int64_t k = key(x, y, z);
        for (auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k, uint32_t(0)));
             it != cells_.end() && it->first == k; ++it) {
          const Triangle& t = triangles_[it->second];
          best = std::min(best, (p - closest_on_triangle(p, t.a, t.b, t.c)).norm());
        }
      }
  return best;
}

PointCloud static_points(const PointCloud& cloud) {
  std::vector<std::size_t> keep;
  for (std::size_t n = 0; n < cloud.size(); ++n) {
    if (!cloud.moving[n]) keep.push_back(n);
  }
  return select(cloud, keep);
}

SimulationOptions handheld_two_hertz(Preset preset, std::size_t frames, uint64_t seed) {
  SimulationOptions options;
  options.preset = preset;
  options.frames = frames;
  options.seed = seed;
  options.stride = 5;
  options.handheld = true;
  options.distortion = false;
  return options;
}

}  // namespace canyon::sim::test
