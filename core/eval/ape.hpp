#pragma once
// Absolute pose error (evo's metrics.APE), per pose of associated (and usually aligned) trajectories.
// trans_part and point_distance: |p_est - p_ref|. Other relations measure E = P^-1 Q, with P the
// estimate and Q the reference.
#include "core/eval/metric_result.hpp"
#include "core/eval/pose_relation.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::eval {

// Throws InputError for unequal lengths or empty trajectories.
MetricResult absolute_pose_error(const Trajectory& reference, const Trajectory& estimate,
                                 PoseRelation relation = PoseRelation::kTranslationPart);

}  // namespace canyon::eval
