#include "tools/sim/factors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/math/se3.hpp"

namespace canyon::sim {
namespace {

// Distance along the horizontal ray from (x, y) in direction (c, s) to where it enters the rectangle;
// infinity when it misses (or starts inside).
double entry_distance(const BuildingBox& b, double x, double y, double c, double s) {
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  const double origin[2] = {x, y}, dir[2] = {c, s}, lo[2] = {b.x0, b.y0}, hi[2] = {b.x1, b.y1};
  bool entered = false;
  for (int a = 0; a < 2; ++a) {
    if (std::abs(dir[a]) < 1e-15) {
      if (origin[a] < lo[a] || origin[a] > hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (lo[a] - origin[a]) / dir[a], t1 = (hi[a] - origin[a]) / dir[a];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      entered = true;
    }
    t_far = std::min(t_far, t1);
  }
  return entered && t_near <= t_far ? t_near : std::numeric_limits<double>::infinity();
}

}  // namespace

double motion_difference(const Eigen::Isometry3d& T_k, const Eigen::Isometry3d& T_next) {
  return se3_log(T_k.inverse() * T_next).norm();
}

double moving_share(const PointCloud& cloud) {
  if (cloud.empty() || !cloud.has_moving()) return 0.0;
  std::size_t moving = 0;
  for (const uint8_t m : cloud.moving) moving += m ? 1 : 0;
  return double(moving) / double(cloud.size());
}

std::array<double, 360> skyline_elevations(const std::vector<BuildingBox>& buildings, const Eigen::Vector3d& sensor,
                                           double range) {
  std::array<double, 360> elevation{};
  std::vector<const BuildingBox*> near;
  for (const BuildingBox& b : buildings) {
    const double dx = std::max({b.x0 - sensor.x(), 0.0, sensor.x() - b.x1});
    const double dy = std::max({b.y0 - sensor.y(), 0.0, sensor.y() - b.y1});
    if (dx * dx + dy * dy <= range * range && b.z_top > sensor.z()) near.push_back(&b);
  }
  for (int k = 0; k < 360; ++k) {
    const double a = k * M_PI / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    for (const BuildingBox* b : near) {
      const double r = entry_distance(*b, sensor.x(), sensor.y(), c, s);
      if (r > range) continue;
      elevation[k] = std::max(elevation[k], std::atan2(b->z_top - sensor.z(), r) * 180.0 / M_PI);
    }
  }
  return elevation;
}

double mask_elevation_deg(const std::vector<BuildingBox>& buildings, const Eigen::Vector3d& sensor, double range) {
  const std::array<double, 360> e = skyline_elevations(buildings, sensor, range);
  double sum = 0.0;
  for (const double v : e) sum += v;
  return sum / 360.0;
}

}  // namespace canyon::sim
