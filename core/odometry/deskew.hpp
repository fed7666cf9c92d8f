#pragma once
// Motion compensation of one sweep under a constant-velocity model: a point measured tau seconds after
// the scan's stamp is moved into the sensor frame at the stamp by exp(tau / dt * log(T_prev_cur)).
#include <Eigen/Geometry>

#include "core/types/point_cloud.hpp"

namespace canyon {

// `motion` is the sensor motion T_prev_cur over `frame_period` seconds. Points keep their order; a cloud
// without per-point times is returned unchanged, and so is a point whose time is not finite or lies more
// than ten sweeps from the stamp (it cannot be placed in the sweep).
PointCloud deskew(const PointCloud& cloud, const Eigen::Isometry3d& motion, double frame_period);

}  // namespace canyon
