#pragma once
// The accuracy of an odometry run against ground truth, as the benchmark paper reports it: evo's RPE
// (delta 1 frame, translation in m and rotation in degrees) and APE after SE(3) alignment.
#include <nlohmann/json.hpp>
#include <string>

#include "core/eval/statistics.hpp"
#include "core/types/trajectory.hpp"

namespace canyon {

struct AccuracyReport {
  eval::Statistics rpe_translation;  // m per frame
  eval::Statistics rpe_rotation_deg;  // deg per frame
  eval::Statistics ape_translation;  // m, after SE(3) alignment
  // "se3"; or "origin" when the positions are collinear (a straight drive), where SE(3) alignment is
  // undetermined and evo refuses it.
  std::string ape_alignment = "se3";
};

// Both trajectories hold one pose per frame, in the same order. Throws InputError on a length mismatch.
AccuracyReport evaluate_accuracy(const Trajectory& ground_truth, const Trajectory& estimate);

nlohmann::json to_json(const eval::Statistics& s);
nlohmann::json to_json(const AccuracyReport& report);

}  // namespace canyon
