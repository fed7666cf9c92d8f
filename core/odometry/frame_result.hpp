#pragma once
// What the odometry reports for one frame: its pose, the registration that gave it, stage times and, for
// the feature-wise methods, the features and the scan-to-scan stage.
#include <cstdint>
#include <string>

#include "core/odometry/stage_times.hpp"
#include "core/registration/result.hpp"

namespace canyon {

struct FeatureCounts {
  std::size_t sharp = 0, less_sharp = 0, flat = 0, less_flat = 0;
};

// How far a frame's pose can be trusted (core/odometry/frame_health.hpp).
enum class FrameVerdict : uint8_t { kOk, kDegenerate, kRecovered, kFailed };

struct FrameHealth {
  FrameVerdict verdict = FrameVerdict::kOk;
  std::string reason;  // why it is not ok; empty when it is
};

// The re-registration of a frame that failed its health check (core/odometry/recovery.hpp).
struct RecoveryReport {
  int hypotheses = 0;      // tried; 0 when the frame needed no recovery
  double ms = 0.0;         // also counted in times.optimize
  std::string hypothesis;  // the best one's name
};

struct FrameResult {
  std::size_t index = 0;  // frames added before this one; run_sequence sets the scan's index in the sequence
  double stamp = 0.0;
  Eigen::Isometry3d T_world_frame = Eigen::Isometry3d::Identity();
  // Of this frame to its target (empty for the first frame); the feature-wise methods report their
  // scan-to-map registration here, or the scan-to-scan one on frames without mapping.
  RegistrationResult registration;
  StageTimes times;
  std::size_t raw_points = 0;
  std::size_t points = 0;  // after range filter and downsampling
  bool keyframe = false;   // the frame went into the local map
  FeatureCounts features;  // feature-wise methods
  std::string odometry_stop;  // feature-wise methods: why scan-to-scan odometry stopped, or was skipped
  FrameHealth health;
  RecoveryReport recovery;
};

}  // namespace canyon
