#pragma once
// One registration of two raw scans with the same frame step as the odometry pipeline (a feature-wise
// method: its odometry over the two frames): what `canyon register` and the pairwise tests run.
#include <string>

#include "core/backend/backend.hpp"
#include "core/odometry/params.hpp"
#include "core/registration/result.hpp"

namespace canyon {

// An InputError about one of the scans (too few points, say) starts with its name: pass the file names.
RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params,
                                  const std::string& target_name = "target", const std::string& source_name = "source");

}  // namespace canyon
