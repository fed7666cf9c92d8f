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

double sweep_middle(const DeskewWindow& window) { return 0.5 * (window.tmin + window.tmax); }

double sweep_middle(const PointCloud& cloud, double frame_period, int threads) {
  const std::optional<DeskewWindow> window = deskew_window(cloud, frame_period, threads);
  return window ? sweep_middle(*window) : 0.0;
}

Eigen::Isometry3d motion_over(const Eigen::Isometry3d& motion, double seconds, double frame_period) {
  if (seconds == 0.0 || !(frame_period > 0.0)) return Eigen::Isometry3d::Identity();
  return se3_exp(se3_log(motion) * (seconds / frame_period));
}

std::optional<DeskewWindow> deskew_window(const PointCloud& cloud, double frame_period, int threads) {
  if (!cloud.has_time() || !(frame_period > 0.0)) return std::nullopt;
  double tmin, tmax;
  time_span(cloud, frame_period, threads, tmin, tmax);
  if (!(tmin <= tmax)) return std::nullopt;  // no usable time at all
  return DeskewWindow{tmin, tmax, std::max(tmax - tmin, 1e-9), usable_limit(frame_period)};
}

DeskewTable redeskew_table(const DeskewWindow& window, const Eigen::Isometry3d& from, double from_period,
                           const Eigen::Isometry3d& to, double to_period, double at, int threads) {
  DeskewTable table;
  table.window = window;
  const Vector6d xi_from = se3_log(from), xi_to = se3_log(to);
  const bool from_identity = xi_from.isZero(0.0);
  table.poses.resize(kDeskewSteps + 1);
  const std::size_t blocks = block_count(table.poses.size(), threads, 128);
  run_tasks(blocks, threads, [&](std::size_t b) {
    const Block r = block(table.poses.size(), blocks, b);
    for (std::size_t s = r.begin; s < r.end; ++s) {
      const double tau = window.tmin + window.span * double(s) / kDeskewSteps;
      const Eigen::Isometry3d pose = se3_exp(xi_to * ((tau - at) / to_period));
      table.poses[s] =
          to_rigidf(from_identity ? pose : pose * se3_exp(xi_from * ((tau - at) / from_period)).inverse());
    }
  });
  return table;
}

DeskewTable deskew_table(const DeskewWindow& window, const Eigen::Isometry3d& motion, double frame_period, double at,
                         int threads) {
  return redeskew_table(window, Eigen::Isometry3d::Identity(), 1.0, motion, frame_period, at, threads);
}

DeskewTable deskew_table(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period, double at,
                         int threads) {
  const std::optional<DeskewWindow> window = deskew_window(cloud, frame_period, threads);
  return window ? deskew_table(*window, motion, frame_period, at, threads) : DeskewTable{};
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
