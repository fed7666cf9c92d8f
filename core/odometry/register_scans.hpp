#pragma once
// One registration of two raw scans with the same frame step as the odometry pipeline: what
// `canyon register` and the pairwise tests run.
#include "core/backend/backend.hpp"
#include "core/odometry/params.hpp"
#include "core/registration/result.hpp"

namespace canyon {

RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params);

}  // namespace canyon
