#pragma once
// Motion compensation of one sweep under a constant-velocity model: a point measured tau seconds after
// the scan's stamp is moved into the sensor frame `at` seconds after it by exp((tau - at) / dt * log(T_prev_cur)).
#include <optional>

#include <Eigen/Geometry>

#include "core/backend/backend.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon {

// The instants a deskew table of `cloud` spans: its usable point times (finite, within ten sweeps of the
// stamp); nullopt when it has none (nothing can be moved). The same for any number of `threads`.
std::optional<DeskewWindow> deskew_window(const PointCloud& cloud, double frame_period, int threads = 1);

// `motion` is the sensor motion T_prev_cur over `frame_period` seconds; pose s of the table moves a point measured
// at the window's s-th instant to where the sensor was `at` seconds after the stamp (0: the stamp itself).
// Backend::deskew applies it where the sweep lives.
DeskewTable deskew_table(const DeskewWindow& window, const Eigen::Isometry3d& motion, double frame_period,
                         double at = 0.0, int threads = 1);
// The same over the cloud's own window; an empty table (which moves nothing) when it has none.
DeskewTable deskew_table(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period,
                         double at = 0.0, int threads = 1);

// The table that takes points already deskewed with `from` (over from_period, to `at`) to where `to` (over
// to_period) puts them: pose s is the second table's pose s times the inverse of the first's, composed in
// double. Applied to a downsampled sweep (each voxel at its points' mean time), it undistorts the sweep again
// with a newer motion without downsampling it and estimating its covariances a second time.
DeskewTable redeskew_table(const DeskewWindow& window, const Eigen::Isometry3d& from, double from_period,
                           const Eigen::Isometry3d& to, double to_period, double at, int threads = 1);

// The table applied on the host: points keep their order and every attribute; a point whose time is not usable
// is left where it is (it cannot be placed in the sweep).
PointCloud deskew(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period, double at = 0.0,
                  int threads = 1);

// The middle of the cloud's usable point times, in seconds after the stamp; 0 without times. The odometry
// undistorts each scan to it: a scan undistorted with a slightly wrong motion is then registered where the
// sensor was mid-sweep, since the error's mean over the sweep vanishes there, while at the stamp the pose is
// off by half of it, and on a map of keyframes that error feeds the next frame's motion and grows.
double sweep_middle(const PointCloud& cloud, double frame_period, int threads = 1);
// The same from the cloud's deskew window (halfway from its first to its last usable time).
double sweep_middle(const DeskewWindow& window);

// The part of `motion` (over frame_period seconds, as above) covered in `seconds`: exp(log(motion) s / period).
Eigen::Isometry3d motion_over(const Eigen::Isometry3d& motion, double seconds, double frame_period);

}  // namespace canyon
