#include "core/odometry/deskew.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/math/se3.hpp"

namespace canyon {

namespace {

// A point's time offset from the stamp is usable when it is finite and within a few sweeps of it; a NaN,
// an infinity or 1e300 from a broken driver field would otherwise turn the whole sweep into NaN.
constexpr double kUsableSweeps = 10.0;

bool usable(double t, double frame_period) { return std::isfinite(t) && std::fabs(t) <= kUsableSweeps * frame_period; }

// The earliest and latest usable point times; tmin > tmax when there is none.
void time_span(const PointCloud& cloud, double frame_period, double& tmin, double& tmax) {
  tmin = INFINITY;
  tmax = -INFINITY;
  for (const double t : cloud.time) {
    if (!usable(t, frame_period)) continue;
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
  }
}

}  // namespace

double sweep_middle(const PointCloud& cloud, double frame_period) {
  if (!cloud.has_time() || !(frame_period > 0.0)) return 0.0;
  double tmin, tmax;
  time_span(cloud, frame_period, tmin, tmax);
  return tmin <= tmax ? 0.5 * (tmin + tmax) : 0.0;
}

Eigen::Isometry3d motion_over(const Eigen::Isometry3d& motion, double seconds, double frame_period) {
  if (seconds == 0.0 || !(frame_period > 0.0)) return Eigen::Isometry3d::Identity();
  return se3_exp(se3_log(motion) * (seconds / frame_period));
}

PointCloud deskew(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period, double at) {
  if (!cloud.has_time() || !(frame_period > 0.0)) return cloud;
  double tmin, tmax;
  time_span(cloud, frame_period, tmin, tmax);
  if (!(tmin <= tmax)) return cloud;  // no usable time at all
  const Vector6d xi = se3_log(motion);
  // The exponential is evaluated at 1024 instants across the sweep rather than once a point: the error is
  // below a micrometre for any realistic motion, at a fraction of the cost.
  constexpr int kSteps = 1024;
  const double span = std::max(tmax - tmin, 1e-9);
  std::vector<Rigidf> table(kSteps + 1);
  for (int s = 0; s <= kSteps; ++s) {
    const double tau = tmin + span * s / kSteps;
    table[s] = to_rigidf(se3_exp(xi * ((tau - at) / frame_period)));
  }
  PointCloud out = cloud;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!usable(cloud.time[i], frame_period)) continue;  // measured at an unknown instant: left as it is
    const int s = int(std::lround((cloud.time[i] - tmin) / span * kSteps));
    out.points[i] = apply(table[std::clamp(s, 0, kSteps)], cloud.points[i]);
  }
  return out;
}

}  // namespace canyon
