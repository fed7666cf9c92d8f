#pragma once
// LOAM's scan-to-scan odometry (shared/docs/loam-family.md C.1, C.2), written once: FeatureOdometry runs it
// for the LOAM family, FeatureMotion (hybrid's coarse step) for its prediction.
#include "core/backend/backend.hpp"
#include "core/odometry/feature_variant.hpp"
#include "core/registration/result.hpp"

namespace canyon {

// Every point as if measured at the sweep's end: the rigid case.
void make_rigid(features::FeatureCloud& c);

// The frame's sharp and flat points against the last frame's less-sharp and less-flat clouds, from `guess`
// (the motion T_last_this). When the last frame has too few features, or the solve ends at a non-finite pose,
// the result is the guess, not converged, and `stop` says why.
RegistrationResult match_last_frame(Backend& backend, const FeatureVariant& variant, const features::FeatureSet& f,
                                    const features::ScanReference& last_corners,
                                    const features::ScanReference& last_surfaces, const Eigen::Isometry3d& guess);

}  // namespace canyon
