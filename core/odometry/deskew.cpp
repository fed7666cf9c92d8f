#include "core/odometry/deskew.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/math/se3.hpp"
#include "core/parallel/host_tasks.hpp"

namespace canyon {

namespace {

// A point's time offset from the stamp is usable when it is finite and within a few sweeps of it; a NaN,
// an infinity or 1e300 from a broken driver field would otherwise turn the whole sweep into NaN.
constexpr double kUsableSweeps = 10.0;

bool usable(double t, double frame_period) { return std::isfinite(t) && std::fabs(t) <= kUsableSweeps * frame_period; }

// Points a block of the parallel loops gets at least: below it a task costs more than its points.
constexpr std::size_t kMinBlockPoints = 8192;

// The earliest and latest usable point times; tmin > tmax when there is none. Minima and maxima of blocks
// combine exactly, in any order.
void time_span(const PointCloud& cloud, double frame_period, int threads, double& tmin, double& tmax) {
  const std::size_t blocks = block_count(cloud.size(), threads, kMinBlockPoints);
  std::vector<double> lo(blocks, INFINITY), hi(blocks, -INFINITY);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(cloud.size(), blocks, b);
    double l = INFINITY, h = -INFINITY;  // in registers: neighbouring blocks' lo and hi share a cache line
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const double t = cloud.time[i];
      if (!usable(t, frame_period)) continue;
      l = std::min(l, t);
      h = std::max(h, t);
    }
    lo[b] = l;
    hi[b] = h;
  });
  tmin = *std::min_element(lo.begin(), lo.end());
  tmax = *std::max_element(hi.begin(), hi.end());
}

}  // namespace

double sweep_middle(const PointCloud& cloud, double frame_period, int threads) {
  if (!cloud.has_time() || !(frame_period > 0.0)) return 0.0;
  double tmin, tmax;
  time_span(cloud, frame_period, threads, tmin, tmax);
  return tmin <= tmax ? 0.5 * (tmin + tmax) : 0.0;
}

Eigen::Isometry3d motion_over(const Eigen::Isometry3d& motion, double seconds, double frame_period) {
  if (seconds == 0.0 || !(frame_period > 0.0)) return Eigen::Isometry3d::Identity();
  return se3_exp(se3_log(motion) * (seconds / frame_period));
}

PointCloud deskew(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period, double at,
                  int threads) {
  if (!cloud.has_time() || !(frame_period > 0.0)) return cloud;
  double tmin, tmax;
  time_span(cloud, frame_period, threads, tmin, tmax);
  if (!(tmin <= tmax)) return cloud;  // no usable time at all
  const Vector6d xi = se3_log(motion);
  // The exponential is evaluated at 1024 instants across the sweep rather than once a point: the error is
  // below a micrometre for any realistic motion, at a fraction of the cost.
  constexpr int kSteps = 1024;
  const double span = std::max(tmax - tmin, 1e-9);
  std::vector<Rigidf> table(kSteps + 1);
  const std::size_t table_blocks = block_count(table.size(), threads, 128);
  run_tasks(table_blocks, threads, [&](std::size_t b) {
    const Block r = block(table.size(), table_blocks, b);
    for (std::size_t s = r.begin; s < r.end; ++s) {
      const double tau = tmin + span * double(s) / kSteps;
      table[s] = to_rigidf(se3_exp(xi * ((tau - at) / frame_period)));
    }
  });
  PointCloud out = cloud;
  const std::size_t blocks = block_count(cloud.size(), threads, kMinBlockPoints);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(cloud.size(), blocks, b);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (!usable(cloud.time[i], frame_period)) continue;  // measured at an unknown instant: left as it is
      const int s = int(std::lround((cloud.time[i] - tmin) / span * kSteps));
      out.points[i] = apply(table[std::clamp(s, 0, kSteps)], cloud.points[i]);
    }
  });
  return out;
}

}  // namespace canyon
