#pragma once
// A run's accuracy against its sequence's ground truth: evaluate_accuracy over the poses of the frames it
// registered, matched to the ground truth by scan index, or why it could not run.
#include <optional>
#include <string>

#include "core/odometry/accuracy.hpp"
#include "core/odometry/run_sequence.hpp"

namespace canyon {

struct RunAccuracy {
  std::optional<AccuracyReport> report;
  std::string skipped;  // why there is no report although the sequence has ground truth (too few poses)
};

// Both empty when the sequence has no ground truth.
RunAccuracy evaluate_run_accuracy(const Sequence& sequence, const SequenceRun& run);

// The report, {"skipped": why}, or null.
nlohmann::json to_json(const RunAccuracy& accuracy);

}  // namespace canyon
