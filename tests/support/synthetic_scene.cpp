#include "tests/support/synthetic_scene.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace canyon::test {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

double hit_box(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0.0, t1 = kNoHit;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return kNoHit;
      continue;
    }
    double ta = (b.min[a] - o[a]) / d[a], tb = (b.max[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kNoHit;
  }
  return t0 > 1e-6 ? t0 : kNoHit;
}

double hit_pole(const Pole& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double ground_z) {
  const double ox = o.x() - p.center.x(), oy = o.y() - p.center.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12) return kNoHit;
  const double b = 2 * (ox * d.x() + oy * d.y());
  const double c = ox * ox + oy * oy - p.radius * p.radius;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return kNoHit;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  if (t <= 1e-6) return kNoHit;
  const double z = o.z() + t * d.z();
  return (z >= ground_z && z <= ground_z + p.height) ? t : kNoHit;
}

}  // namespace

SyntheticScene make_street_scene(uint32_t seed, double length) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SyntheticScene s;
  // Buildings: blocks along both sides of a 16 m wide street, with gaps (cross streets) and setbacks.
  for (int side = -1; side <= 1; side += 2) {
    double x = -length / 2;
    while (x < length / 2) {
      const double w = 10.0 + 25.0 * u(rng);
      const double setback = 8.0 + 3.0 * u(rng);
      const double depth = 10.0 + 10.0 * u(rng);
      const double h = 6.0 + 30.0 * u(rng);
      const double y0 = side > 0 ? setback : -setback - depth;
      s.boxes.push_back({{x, y0, 0.0}, {x + w, y0 + depth, h}});
      x += w + (u(rng) < 0.3 ? 12.0 : 1.0 + 2.0 * u(rng));
    }
  }
  // Poles along the kerbs and parked cars.
  for (double x = -length / 2; x < length / 2; x += 12.0 + 8.0 * u(rng)) {
    const double side = u(rng) < 0.5 ? -1.0 : 1.0;
    s.poles.push_back({{x, side * (6.5 + 0.5 * u(rng))}, 0.12 + 0.1 * u(rng), 4.0 + 4.0 * u(rng)});
  }
  for (double x = -length / 2; x < length / 2; x += 7.0 + 10.0 * u(rng)) {
    const double side = u(rng) < 0.5 ? -1.0 : 1.0;
    const double y = side * (4.5 + 0.5 * u(rng));
    const double yaw_len = 4.0 + 1.0 * u(rng);
    s.boxes.push_back({{x, y - 0.9, 0.0}, {x + yaw_len, y + 0.9, 1.4 + 0.3 * u(rng)}});
  }
  return s;
}

SyntheticScene make_corridor_scene(double length) {
  SyntheticScene s;
  s.boxes.push_back({{-length / 2, 4.0, 0.0}, {length / 2, 5.0, 12.0}});
  s.boxes.push_back({{-length / 2, -5.0, 0.0}, {length / 2, -4.0, 12.0}});
  return s;
}

PointCloud scan_scene(const SyntheticScene& scene, const Eigen::Isometry3d& T_world_sensor, const SweepParams& p) {
  PointCloud cloud;
  std::mt19937 rng(p.seed);
  std::normal_distribution<double> noise(0.0, p.range_noise);
  const Eigen::Vector3d o = T_world_sensor.translation();
  const Eigen::Matrix3d R = T_world_sensor.linear();
  const double sweep_time = 0.1;
  for (int c = 0; c < p.columns; ++c) {
    const double az = 2.0 * M_PI * c / p.columns;
    for (int ring = 0; ring < p.rings; ++ring) {
      const double el = (p.min_elevation_deg + (p.max_elevation_deg - p.min_elevation_deg) * ring / (p.rings - 1)) *
                        M_PI / 180.0;
      const Eigen::Vector3d d_sensor(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const Eigen::Vector3d d = R * d_sensor;
      double t = kNoHit;
      if (d.z() < -1e-9) t = (scene.ground_z - o.z()) / d.z();
      for (const auto& b : scene.boxes) t = std::min(t, hit_box(b, o, d));
      for (const auto& pole : scene.poles) t = std::min(t, hit_pole(pole, o, d, scene.ground_z));
      if (!(t <= p.max_range)) continue;
      const double range = p.range_noise > 0 ? t + noise(rng) : t;
      const Eigen::Vector3d q = range * d_sensor;
      cloud.points.push_back({float(q.x()), float(q.y()), float(q.z())});
      cloud.ring.push_back(uint16_t(ring));
      cloud.time.push_back(float(sweep_time * c / p.columns));
    }
  }
  return cloud;
}

}  // namespace canyon::test
