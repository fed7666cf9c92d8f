#include "core/odometry/deskew.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "core/math/se3.hpp"
#include "core/parallel/host_tasks.hpp"

namespace canyon {

namespace {

// A point's time offset from the stamp is usable when it is finite and within a few sweeps of it
// (core/math/deskew_point.hpp's usable_time); the bound of |t|.
double usable_limit(double frame_period) {
  constexpr double kUsableSweeps = 10.0;
  const double limit = kUsableSweeps * frame_period;
  return std::isfinite(limit) ? limit : DBL_MAX;
}

// Points a block of the parallel loops gets at least: below it a task costs more than its points.
constexpr std::size_t kMinBlockPoints = 8192;

// The earliest and latest usable point times; tmin > tmax when there is none. Minima and maxima of blocks
// combine exactly, in any order.
void time_span(const PointCloud& cloud, double frame_period, int threads, double& tmin, double& tmax) {
  const double limit = usable_limit(frame_period);
  const std::size_t blocks = block_count(cloud.size(), threads, kMinBlockPoints);
  std::vector<double> lo(blocks, INFINITY), hi(blocks, -INFINITY);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(cloud.size(), blocks, b);
    double l = INFINITY, h = -INFINITY;  // in registers: neighbouring blocks' lo and hi share a cache line
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (!usable_time(cloud.time[i], limit)) continue;
      const double t = cloud.time[i];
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

DeskewTable deskew_table(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period, double at,
                         int threads) {
  DeskewTable table;
  if (!cloud.has_time() || !(frame_period > 0.0)) return table;
  double tmin, tmax;
  time_span(cloud, frame_period, threads, tmin, tmax);
  if (!(tmin <= tmax)) return table;  // no usable time at all
  table.window = {tmin, std::max(tmax - tmin, 1e-9), usable_limit(frame_period)};
  const Vector6d xi = se3_log(motion);
  table.poses.resize(kDeskewSteps + 1);
  const std::size_t blocks = block_count(table.poses.size(), threads, 128);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(table.poses.size(), blocks, b);
    for (std::size_t s = r.begin; s < r.end; ++s) {
      const double tau = tmin + table.window.span * double(s) / kDeskewSteps;
      table.poses[s] = to_rigidf(se3_exp(xi * ((tau - at) / frame_period)));
    }
  });
  return table;
}

PointCloud deskew(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period, double at,
                  int threads) {
  const DeskewTable table = deskew_table(cloud, motion, frame_period, at, threads);
  if (table.poses.empty()) return cloud;
  PointCloud out = cloud;
  const std::size_t blocks = block_count(cloud.size(), threads, kMinBlockPoints);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(cloud.size(), blocks, b);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      out.points[i] = deskew_point(table.poses.data(), table.window, cloud.time[i], cloud.points[i]);
    }
  });
  return out;
}

}  // namespace canyon
