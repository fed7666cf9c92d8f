#pragma once
// Deskew, point by point: a point measured `t` seconds after the sweep's stamp is moved by the pose of the
// table's instant nearest to t. The table (kDeskewSteps + 1 poses evenly spaced over the sweep's usable
// times) is built once a sweep on the host (core/odometry/deskew.hpp); every backend's loop over the points
// calls deskew_point, so the CPU and the GPU move each point the same way.
#include <math.h>

#include "core/math/rigid.hpp"

namespace canyon {

// The exponential is evaluated at this many intervals across the sweep rather than once a point: the error
// is below a micrometre for any realistic motion, at a fraction of the cost.
constexpr int kDeskewSteps = 1024;

// The instants the table spans and the times a point may have to be moved.
struct DeskewWindow {
  double tmin = 0.0;   // the table's first instant, seconds after the stamp
  double span = 1.0;   // from its first to its last instant (> 0)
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

// `table` holds kDeskewSteps + 1 poses; a point whose time is not usable is left where it is.
CANYON_HD Vec3f deskew_point(const Rigidf* table, const DeskewWindow& w, float t, Vec3f p) {
  return usable_time(t, w.limit) ? apply(table[deskew_step(t, w)], p) : p;
}

}  // namespace canyon
