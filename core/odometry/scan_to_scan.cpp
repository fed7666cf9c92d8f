#include "core/odometry/scan_to_scan.hpp"

#include <algorithm>
#include <string>

namespace canyon {

void make_rigid(features::FeatureCloud& c) { std::fill(c.s.begin(), c.s.end(), 1.0f); }

RegistrationResult match_last_frame(Backend& backend, const FeatureVariant& variant, const features::FeatureSet& f,
                                    const features::ScanReference& last_corners,
                                    const features::ScanReference& last_surfaces, const Eigen::Isometry3d& guess) {
  RegistrationResult result;
  if (last_corners.size() <= variant.min_last_corners || last_surfaces.size() <= variant.min_last_surfaces) {
    result.T_target_source = guess;
    result.stop = "skipped: the last frame has " + std::to_string(last_corners.size()) + " less-sharp and " +
                  std::to_string(last_surfaces.size()) + " less-flat points (needs more than " +
                  std::to_string(variant.min_last_corners) + " and " + std::to_string(variant.min_last_surfaces) +
                  "); kept the prediction";
    return result;
  }
  const features::ScanMatcher edges(FeatureFactorKind::kLine, f.sharp, last_corners, variant.scan_match);
  const features::ScanMatcher planes(FeatureFactorKind::kPlane, f.flat, last_surfaces, variant.scan_match);
  if (variant.two_step_odometry) {
    // LeGO-LOAM: the ground's planes fix roll, pitch and z, then the edges yaw, x and y.
    FeatureSolverParams ground = variant.odometry, edge = variant.odometry;
    ground.free = {true, true, false, false, false, true};
    edge.free = {false, false, true, true, true, false};
    const RegistrationResult first = align_features(backend, {&planes}, guess, ground);
    const Eigen::Isometry3d after_ground = first.T_target_source.matrix().allFinite() ? first.T_target_source : guess;
    result = align_features(backend, {&edges}, after_ground, edge);
    result.stop = "ground: " + first.stop + "; edges: " + result.stop;
  } else {
    result = align_features(backend, {&edges, &planes}, guess, variant.odometry);
  }
  if (!result.T_target_source.matrix().allFinite()) {
    result.T_target_source = guess;
    result.converged = false;
    result.stop = "non-finite pose, kept the prediction";
  }
  return result;
}

}  // namespace canyon
