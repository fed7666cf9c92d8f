#pragma once
// Relative pose error (evo's metrics.RPE). For each selected pair (i, j), with Q the reference and P
// the estimate, the error pose is E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), measured by the pose relation.
// Inverses of poses are taken as [R^T | -R^T t], as evo does, which matters for the 7-digit rotations
// of trajectory files.
#include "core/eval/metric_result.hpp"
#include "core/eval/pose_pairs.hpp"
#include "core/eval/pose_relation.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::eval {

struct RpeOptions {
  PairOptions pairs;
  PoseRelation relation = PoseRelation::kTranslationPart;
  bool pairs_from_reference = false;  // evo picks the pairs on the estimate unless told otherwise
};

// Trajectories of equal length, already associated. Throws InputError for unequal lengths, fewer than
// two poses or a delta that selects no pair.
MetricResult relative_pose_error(const Trajectory& reference, const Trajectory& estimate, const RpeOptions& options = {});

}  // namespace canyon::eval
