#pragma once
// Aligning an estimate to its reference before a metric (evo's trajectory.align / align_origin and
// geometry.umeyama_alignment).
//   se3     rigid Umeyama fit of the estimate's positions to the reference's, applied as T * P_i
//   sim3    Umeyama with scale: positions scaled by s first, then T * P_i
//   scale   only the scale of the Sim(3) fit
//   origin  left-multiply by Q_0 P_0^-1, so the first poses coincide
// RPE is invariant to a rigid left transform, so only a scale changes it.
#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "core/types/trajectory.hpp"

namespace canyon::eval {

enum class AlignmentMode { kNone, kSe3, kSim3, kScale, kOrigin };

// target ~ scale * rotation * source + translation.
struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
};

// Least-squares fit of 3xn point sets (Umeyama 1991). Throws InputError when the sizes differ or the
// cross-covariance has fewer than 2 singular values above machine epsilon (too few or collinear points).
Similarity umeyama_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, bool with_scale);

struct Alignment {
  Trajectory aligned;  // the estimate, moved
  Similarity transform;
};

// Aligns `estimate` to `reference` (the same length). n_to_align > 0 fits only the first n poses
// (evo's --n_to_align); 0 fits them all.
Alignment align_trajectory(const Trajectory& estimate, const Trajectory& reference, AlignmentMode mode,
                           std::size_t n_to_align = 0);

// "none", "se3", "sim3", "scale", "origin".
std::string to_string(AlignmentMode mode);

}  // namespace canyon::eval
