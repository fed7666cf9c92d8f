#pragma once
// One registration of two raw scans with the same preprocessing, features and target as the odometry
// pipeline: what `canyon register` and the pairwise tests run.
#include "core/backend/backend.hpp"
#include "core/odometry/params.hpp"
#include "core/registration/methods.hpp"
#include "core/registration/result.hpp"

namespace canyon {

struct PreparedScan {
  std::unique_ptr<BackendCloud> cloud;  // downsampled, with covariances when the method needs them
};

// Throws InputError when `after` points (of `before` raw ones) are too few for the method.
void require_points(const Method& method, const OdometryParams& params, std::size_t after, std::size_t before);

// Range filter, downsampling and (for methods that need them) covariances. Throws InputError when too few
// points remain.
PreparedScan prepare_scan(Backend& backend, const PointCloud& scan, const OdometryParams& params);

// The correspondence settings of params' method.
CorrespondenceParams correspondence_params(const OdometryParams& params);

RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params);

}  // namespace canyon
