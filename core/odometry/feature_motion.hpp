#pragma once
// hybrid's coarse step, the paper's proposal (Huang et al., Sec. V): the motion from the last scan to this one
// by a feature-wise method's scan-to-scan odometry (edges and planes of the scan lines, LOAM's factors), from
// which the point-wise method refines the pose. Each scan is taken as rigid: the refinement deskews.
//
// The odometry asks for it only when a frame fails from the constant-velocity guess, so the scans in between
// are kept as they came and their features extracted only when an estimate needs them.
#include <memory>
#include <string>

#include "core/backend/backend.hpp"
#include "core/odometry/feature_variant.hpp"
#include "core/types/point_cloud.hpp"

namespace canyon {

struct MotionEstimate {
  bool matched = false;  // the solve ran; otherwise `motion` is the guess
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  // T_last_this
  std::string stop;  // why the solve ended, or why there was none
  double features_ms = 0.0, optimize_ms = 0.0;
};

class FeatureMotion {
 public:
  // `variant` names a feature-wise method (core/odometry/feature_variant.hpp) whose front end and odometry
  // are used. The backend must outlive this and run the feature factors.
  FeatureMotion(Backend& backend, const std::string& variant, const LoamParams& params);
  // The motion from the last scan advanced past to this one, from `guess`.
  MotionEstimate estimate(const PointCloud& scan, const Eigen::Isometry3d& guess);
  // `scan` becomes the reference once the odometry has taken its frame (with its features when the last
  // estimate was of it); a scan without usable rings or features leaves none, and the next estimate keeps its
  // guess.
  void advance(const PointCloud& scan);

 private:
  struct Reference {
    std::unique_ptr<features::ScanReference> corners, surfaces;
  };
  // Throws InputError when the scan has no usable rings or features.
  features::FeatureSet extract(const PointCloud& scan) const;
  Reference reference_of(features::FeatureSet f) const;

  Backend& backend_;
  FeatureVariant variant_;
  // The reference as measured, until an estimate needs its features (assigned, not rebuilt, so its buffers
  // stay from frame to frame).
  PointCloud last_scan_;
  bool last_scan_pending_ = false;
  Reference last_, next_;  // next_: this frame's scan, when it was estimated and had features
  bool estimated_ = false;  // estimate() ran since the last advance()
};

}  // namespace canyon
