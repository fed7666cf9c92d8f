#include "core/odometry/run_accuracy.hpp"

#include "core/types/error.hpp"

namespace canyon {

RunAccuracy evaluate_run_accuracy(const Sequence& sequence, const SequenceRun& run) {
  RunAccuracy out;
  if (!sequence.ground_truth) return out;
  const Trajectory& truth = *sequence.ground_truth;
  Trajectory gt;
  for (const FrameResult& f : run.frames) {
    if (f.index >= truth.size()) {
      out.skipped = "the ground truth has " + std::to_string(truth.size()) + " poses, the run reaches scan " +
                    std::to_string(f.index);
      return out;
    }
    gt.push_back(truth.stamps[f.index], truth.poses[f.index]);
  }
  try {
    out.report = evaluate_accuracy(gt, run.trajectory);
  } catch (const InputError& e) {
    out.skipped = e.what();
  }
  return out;
}

nlohmann::json to_json(const RunAccuracy& accuracy) {
  if (accuracy.report) return to_json(*accuracy.report);
  if (!accuracy.skipped.empty()) return {{"skipped", accuracy.skipped}};
  return nullptr;
}

}  // namespace canyon
