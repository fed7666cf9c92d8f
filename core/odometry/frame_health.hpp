#pragma once
// A verdict for every frame, from what every method already reports: did the solver converge, what share of
// the scan found a correspondence, and is the translation constrained in every direction (the degeneracy
// test of Zhang, Kaess and Singh, ICRA 2016, on H's translation block, made scale-free as the ratio of its
// smallest to its largest eigenvalue so that one threshold serves every method and scene size).
#include <string>

#include "core/odometry/frame_result.hpp"
#include "core/odometry/params.hpp"

namespace canyon {

// "ok", "degenerate", "recovered" or "failed".
const char* verdict_name(FrameVerdict verdict);

// The first frame (nothing to register to) is ok. A frame fails when its pose is the prediction kept after a
// non-finite solve, when the solver did not converge, or (point-wise methods, whose inliers are scan points)
// when fewer than health.min_inlier_ratio of the downsampled points matched, or fewer than
// health.min_relative_inlier_ratio times typical_inlier_ratio (the recent frames' share; 0: not known). A frame
// that passes is degenerate when H's translation block has an eigenvalue ratio below
// health.min_translation_conditioning.
FrameHealth assess_frame(const FrameResult& frame, bool point_wise, const HealthParams& params,
                         double typical_inlier_ratio = 0.0);

}  // namespace canyon
