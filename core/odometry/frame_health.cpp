#include "core/odometry/frame_health.hpp"

#include <Eigen/Eigenvalues>
#include <cstdio>

namespace canyon {
namespace {

std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * share);
  return buf;
}

// Smallest over largest eigenvalue of H's translation block (tangent order: rotation, then translation).
double translation_conditioning(const Matrix6d& H) {
  const Eigen::Matrix3d block = H.bottomRightCorner<3, 3>();
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(block, Eigen::EigenvaluesOnly).eigenvalues();
  return eig(2) > 0.0 ? std::max(eig(0), 0.0) / eig(2) : 0.0;
}

}  // namespace

const char* verdict_name(FrameVerdict verdict) {
  switch (verdict) {
    case FrameVerdict::kOk: return "ok";
    case FrameVerdict::kDegenerate: return "degenerate";
    case FrameVerdict::kRecovered: return "recovered";
    case FrameVerdict::kFailed: return "failed";
  }
  return "?";
}

FrameHealth assess_frame(const FrameResult& frame, bool point_wise, const HealthParams& params,
                         double typical_inlier_ratio) {
  const RegistrationResult& r = frame.registration;
  if (r.stop.empty() && r.iterations == 0) return {FrameVerdict::kOk, "first frame"};
  if (!r.converged) return {FrameVerdict::kFailed, "not converged (" + r.stop + ")"};
  if (point_wise && frame.points > 0) {
    const double share = double(r.inliers) / double(frame.points);
    if (share < params.min_inlier_ratio) {
      return {FrameVerdict::kFailed,
              percent(share) + " of the points matched, fewer than " + percent(params.min_inlier_ratio)};
    }
    if (typical_inlier_ratio > 0.0 && share < params.min_relative_inlier_ratio * typical_inlier_ratio) {
      return {FrameVerdict::kFailed, percent(share) + " of the points matched, under " +
                                         percent(params.min_relative_inlier_ratio) + " of the recent frames' " +
                                         percent(typical_inlier_ratio)};
    }
  }
  const double conditioning = translation_conditioning(r.H);
  if (conditioning < params.min_translation_conditioning) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "translation weakly constrained (eigenvalue ratio %.3g < %.3g)", conditioning,
                  params.min_translation_conditioning);
    return {FrameVerdict::kDegenerate, buf};
  }
  return {FrameVerdict::kOk, ""};
}

}  // namespace canyon
