#include "core/odometry/recovery.hpp"

#include <algorithm>
#include <cstdio>

#include "core/registration/solver.hpp"

namespace canyon {
namespace {

std::string turn_name(const char* axis, double deg) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "travel, %s %+g deg", axis, deg);
  return buf;
}

}  // namespace

bool better_registration(const RegistrationResult& a, const RegistrationResult& b) {
  if (a.converged != b.converged) return a.converged;
  if (a.inliers != b.inliers) return a.inliers > b.inliers;
  return a.error < b.error;
}

std::vector<Hypothesis> recovery_hypotheses(const Eigen::Isometry3d& T_target_last, const Eigen::Isometry3d& motion,
                                            const RecoveryParams& params) {
  std::vector<Hypothesis> out{{T_target_last, "zero motion"}, {T_target_last * motion, "prediction"}};
  auto travel = [&](const Eigen::Vector3d& axis, double deg, const char* name) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = motion.linear().transpose() * motion.translation();  // the world direction kept
    T.linear() = Eigen::AngleAxisd(deg * M_PI / 180.0, axis).toRotationMatrix();
    out.push_back({T_target_last * T, turn_name(name, deg)});
  };
  travel(Eigen::Vector3d::UnitZ(), 0.0, "yaw");
  for (double deg : params.yaw_offsets_deg) travel(Eigen::Vector3d::UnitZ(), deg, "yaw");
  for (double deg : params.tilt_offsets_deg) {
    travel(Eigen::Vector3d::UnitX(), deg, "roll");
    travel(Eigen::Vector3d::UnitY(), deg, "pitch");
  }
  return out;
}

Recovery::Recovery(Backend& backend, const OdometryParams& params) : backend_(backend), params_(params) {
  coarse_.solver = SolverKind::kGaussNewton;
  coarse_.gauss_newton = params.solver;
  coarse_.gauss_newton.max_iterations = params.recovery.coarse_iterations;
  // A hypothesis is no pose to hold where the scene says little (solution remapping holds the prediction).
  coarse_.gauss_newton.degeneracy_ratio = 0.0;
  coarse_.correspondence.factor = FactorKind::kGicp;
  coarse_.correspondence.neighbor_voxels = 1;
}

// A part that stays (a keyframe still in the local map) keeps its coarse clouds: only new parts are downsampled.
void Recovery::set_target(std::vector<TargetPart> parts) {
  std::vector<CoarsePart> kept(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    kept[i].cloud = parts[i].cloud;
    for (CoarsePart& old : coarse_parts_) {
      if (old.cloud == parts[i].cloud) kept[i] = std::move(old);
    }
  }
  parts_ = std::move(parts);
  coarse_parts_ = std::move(kept);
  levels_.clear();
}

std::unique_ptr<BackendCloud> Recovery::coarse_cloud(const BackendCloud& cloud, float leaf) {
  auto coarse = backend_.downsample(cloud, DownsampleParams{leaf, 0.0f, 1e9f});
  if (int(coarse->size()) < params_.covariance.k) return nullptr;
  backend_.estimate_covariances(*coarse, params_.covariance);
  return coarse;
}

// Each part downsampled to the level's leaf with its own covariances (the methods without covariances have
// none on their clouds), then one Gaussian voxel map of twice the leaf.
Recovery::Level Recovery::build_level(std::size_t l, float source_leaf) {
  Level level;
  level.source_leaf = source_leaf;
  std::vector<TargetPart> coarse;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    CoarsePart& part = coarse_parts_[i];
    if (!part.made[l]) part.levels[l] = coarse_cloud(*parts_[i].cloud, source_leaf);
    part.made[l] = true;
    if (part.levels[l]) coarse.push_back({part.levels[l].get(), parts_[i].T_target_part});
  }
  if (!coarse.empty()) {
    level.target = backend_.build_target(coarse, TargetParams{TargetKind::kVoxelMap, 2.0f * source_leaf, {}});
  }
  return level;
}

RecoveryOutcome Recovery::run(const FrameStep& step, const BackendTarget& fine_target, const BackendCloud& cloud,
                              const std::vector<Hypothesis>& hypotheses,
                              const std::function<bool(const RegistrationResult&)>& accept) {
  const float leaf = params_.recovery.coarse_leaf;
  if (levels_.empty()) {
    levels_.push_back(build_level(0, leaf));
    levels_.push_back(build_level(1, 0.5f * leaf));
  }
  // The frame at each level's leaf, once for all hypotheses; null where too few points are left for a
  // covariance, and the hypothesis then goes on to the next level as it is.
  std::vector<std::unique_ptr<BackendCloud>> sources;
  for (const Level& level : levels_) sources.push_back(level.target ? coarse_cloud(cloud, level.source_leaf) : nullptr);

  // Every hypothesis coarse to fine, ranked by the share of the frame's points matched at the last level...
  struct Candidate {
    Eigen::Isometry3d T;
    double score;
    const Hypothesis* from;
  };
  std::vector<Candidate> candidates;
  for (const Hypothesis& h : hypotheses) {
    Candidate c{h.T_target_frame, 0.0, &h};
    for (std::size_t l = 0; l < levels_.size(); ++l) {
      if (!sources[l]) continue;  // the level's target is there whenever its source is
      const RegistrationResult r = align(backend_, *levels_[l].target, *sources[l], c.T, coarse_);
      if (!r.T_target_source.matrix().allFinite()) continue;
      c.T = r.T_target_source;
      c.score = double(r.inliers) / double(sources[l]->size());
    }
    candidates.push_back(c);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  // ...then the method itself from the best, and from the next only while the result is not accepted: a wrong
  // hypothesis costs the method its whole iteration cap, a right one a few iterations.
  RecoveryOutcome best;
  for (const Candidate& c : candidates) {
    RegistrationResult fine = step.align_from_hypothesis(fine_target, cloud, c.T);
    ++best.tried;
    if (!fine.T_target_source.matrix().allFinite()) continue;
    const bool accepted = accept(fine);
    if (best.hypothesis.empty() || accepted || better_registration(fine, best.registration)) {
      best.registration = std::move(fine);
      best.hypothesis = c.from->name;
      best.accepted = accepted;
    }
    if (accepted) break;
  }
  return best;
}

}  // namespace canyon
