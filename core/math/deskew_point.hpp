#pragma once
// Deskew, point by point: a point measured `t` seconds after the sweep's stamp is moved by the pose of the
// table's instant nearest to t. The table (kDeskewSteps + 1 poses evenly spaced over the sweep's usable
// times) is built once a sweep on the host (core/odometry/deskew.hpp); every backend's loop over the points
// calls deskew_point, so the CPU and the GPU move each point the same way.
#include <math.h>

#include "core/math/rigid.hpp"
#include "core/math/vec.hpp"

namespace canyon {

// The exponential is evaluated at this many intervals across the sweep rather than once a point: the error
// is below a micrometre for any realistic motion, at a fraction of the cost.
constexpr int kDeskewSteps = 1024;

// The instants the table spans and the times a point may have to be moved.
struct DeskewWindow {
  double tmin = 0.0;   // the table's first instant, seconds after the stamp
  double tmax = 1.0;   // the latest usable time
  double span = 1.0;   // from its first to its last instant: tmax - tmin, at least 1 ns
  double limit = 0.0;  // a time is usable when |t| <= limit (finite): a few sweeps around the stamp
};

// A NaN, an infinity or 1e300 from a broken driver field fails the test (NaN compares false), so a point
// measured at an unknown instant is never moved and never turns the sweep into NaN.
CANYON_HD bool usable_time(float t, double limit) { return fabs(double(t)) <= limit; }

// The table entry for a usable time t, clamped to the table.
CANYON_HD int deskew_step(float t, const DeskewWindow& w) {
  const long s = lround((double(t) - w.tmin) / w.span * kDeskewSteps);
  return int(s < 0 ? 0 : s > kDeskewSteps ? kDeskewSteps : s);
}

// The pose of the table that moves a point measured at t; -1 when t is not usable: the point (and its
// covariance) is left where it is.
CANYON_HD int deskew_pose(float t, const DeskewWindow& w) { return usable_time(t, w.limit) ? deskew_step(t, w) : -1; }

// `table` holds kDeskewSteps + 1 poses.
CANYON_HD Vec3f deskew_point(const Rigidf* table, const DeskewWindow& w, float t, Vec3f p) {
  const int k = deskew_pose(t, w);
  return k < 0 ? p : apply(table[k], p);
}

// A downsampled sweep's covariance moves with its point (the voxel's mean time picks the pose).
CANYON_HD Sym3f deskew_covariance(const Rigidf* table, const DeskewWindow& w, float t, const Sym3f& c) {
  const int k = deskew_pose(t, w);
  return k < 0 ? c : rotate(table[k].R, c);
}

}  // namespace canyon
