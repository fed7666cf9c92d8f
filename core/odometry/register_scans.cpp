#include "core/odometry/register_scans.hpp"

#include <algorithm>

#include "core/registration/methods.hpp"
#include "core/registration/solver.hpp"
#include "core/types/error.hpp"

namespace canyon {

void require_points(const Method& method, const OdometryParams& params, std::size_t after, std::size_t before) {
  const std::size_t needed = std::max<std::size_t>(method.needs_covariances ? params.covariance.k : 0, 10);
  if (after < needed) {
    throw InputError("scan has " + std::to_string(after) + " points after range filter and downsampling (" +
                     std::to_string(before) + " before); " + method.name + " needs at least " +
                     std::to_string(needed));
  }
}

PreparedScan prepare_scan(Backend& backend, const PointCloud& scan, const OdometryParams& params) {
  const Method& method = find_method(params.method);
  check_consistent(scan, "scan");
  PreparedScan out;
  out.cloud = backend.downsample(*backend.upload(scan), params.downsample);
  require_points(method, params, out.cloud->size(), scan.size());
  if (method.needs_covariances) backend.estimate_covariances(*out.cloud, params.covariance);
  return out;
}

CorrespondenceParams correspondence_params(const OdometryParams& params) {
  CorrespondenceParams c;
  c.factor = find_method(params.method).factor;
  c.max_distance = params.max_correspondence_distance;
  c.neighbor_voxels = params.neighbor_voxels;
  c.kernel = RobustKernel{params.huber_delta};
  return c;
}

RegistrationResult register_scans(Backend& backend, const PointCloud& target, const PointCloud& source,
                                  const Eigen::Isometry3d& initial_guess, const OdometryParams& params) {
  validate(params);
  const Method& method = find_method(params.method);
  const PreparedScan t = prepare_scan(backend, target, params);
  const PreparedScan s = prepare_scan(backend, source, params);
  const auto target_structure = backend.build_target({{t.cloud.get(), to_rigidf(Eigen::Isometry3d::Identity())}},
                                                     TargetParams{method.target, params.voxel_resolution});
  return align(backend, *target_structure, *s.cloud, initial_guess, correspondence_params(params), params.solver);
}

}  // namespace canyon
