// Every figure evo itself computed on its own test data (evo_reference.json) reproduced to
// max(1e-6 relative, 1e-12 absolute), with the same number of pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "core/eval/alignment.hpp"
#include "core/eval/ape.hpp"
#include "core/eval/association.hpp"
#include "core/eval/rpe.hpp"
#include "core/io/trajectory_io.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::eval {
namespace {

std::filesystem::path evo_dir() { return test::data_dir() / "evo_trajectories"; }

nlohmann::json reference_results() {
  std::ifstream in(evo_dir() / "evo_reference.json");
  return nlohmann::json::parse(in).at("results");
}

// The pair count evo used is not stored, but sse / rmse^2 gives it back.
std::size_t expected_count(const nlohmann::json& stats) {
  const double rmse = stats.at("rmse").get<double>();
  return std::size_t(std::llround(stats.at("sse").get<double>() / (rmse * rmse)));
}

void expect_matches(const nlohmann::json& expected, const MetricResult& r, const std::string& what) {
  EXPECT_EQ(r.errors.size(), expected_count(expected)) << what;
  EXPECT_EQ(r.pairs.size(), r.errors.size()) << what;
  const std::map<std::string, double> actual{{"rmse", r.statistics.rmse}, {"mean", r.statistics.mean},
                                             {"median", r.statistics.median}, {"std", r.statistics.std},
                                             {"min", r.statistics.min}, {"max", r.statistics.max},
                                             {"sse", r.statistics.sse}};
  for (const auto& [name, value] : actual) {
    const double want = expected.at(name).get<double>();
    EXPECT_NEAR(value, want, std::max(1e-6 * std::abs(want), 1e-12)) << what << " " << name;
  }
}

using Metric = std::function<MetricResult(const Trajectory& ref, const Trajectory& est)>;

MetricResult rpe(const Trajectory& ref, const Trajectory& est, double delta, DeltaUnit unit, bool all_pairs,
                 PoseRelation relation) {
  RpeOptions o;
  o.pairs.delta = delta;
  o.pairs.unit = unit;
  o.pairs.all_pairs = all_pairs;
  o.relation = relation;
  return relative_pose_error(ref, est, o);
}

MetricResult ape(const Trajectory& ref, const Trajectory& est, AlignmentMode mode) {
  return absolute_pose_error(ref, align_trajectory(est, ref, mode).aligned);
}

const std::map<std::string, Metric>& metrics() {
  static const std::map<std::string, Metric> m{
      {"rpe_trans_d1_frames",
       [](const Trajectory& r, const Trajectory& e) {
         return rpe(r, e, 1, DeltaUnit::kFrames, false, PoseRelation::kTranslationPart);
       }},
      {"rpe_rotdeg_d1_frames",
       [](const Trajectory& r, const Trajectory& e) {
         return rpe(r, e, 1, DeltaUnit::kFrames, false, PoseRelation::kAngleDeg);
       }},
      {"rpe_trans_d10_meters",
       [](const Trajectory& r, const Trajectory& e) {
         return rpe(r, e, 10, DeltaUnit::kMeters, false, PoseRelation::kTranslationPart);
       }},
      {"rpe_trans_d100_frames_allpairs",
       [](const Trajectory& r, const Trajectory& e) {
         return rpe(r, e, 100, DeltaUnit::kFrames, true, PoseRelation::kTranslationPart);
       }},
      {"ape_trans_noalign", [](const Trajectory& r, const Trajectory& e) { return ape(r, e, AlignmentMode::kNone); }},
      {"ape_trans_se3align", [](const Trajectory& r, const Trajectory& e) { return ape(r, e, AlignmentMode::kSe3); }},
      {"ape_trans_sim3align", [](const Trajectory& r, const Trajectory& e) { return ape(r, e, AlignmentMode::kSim3); }},
  };
  return m;
}

void check_all_metrics(const nlohmann::json& expected, const Trajectory& ref, const Trajectory& est,
                       const std::string& sequence) {
  std::size_t checked = 0;
  for (const auto& [name, stats] : expected.items()) {
    if (!stats.is_object()) continue;
    ASSERT_TRUE(metrics().count(name)) << "no canyon metric for evo's " << name;
    expect_matches(stats, metrics().at(name)(ref, est), sequence + " " + name);
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

void check_kitti_sequence(const std::string& name, const std::string& estimate_file) {
  const Trajectory ref = read_trajectory(evo_dir() / "KITTI_00_gt.txt", TrajectoryFormat::kKitti);
  const Trajectory est = read_trajectory(evo_dir() / estimate_file, TrajectoryFormat::kKitti);
  check_all_metrics(reference_results().at(name), ref, est, name);
}

TEST(EvoReference, Kitti00Orb) {
  CANYON_REQUIRE_DATA("evo_trajectories");
  check_kitti_sequence("KITTI_00_ORB", "KITTI_00_ORB.txt");
}

TEST(EvoReference, Kitti00Sptam) {
  CANYON_REQUIRE_DATA("evo_trajectories");
  check_kitti_sequence("KITTI_00_SPTAM", "KITTI_00_SPTAM.txt");
}

TEST(EvoReference, Fr2DeskOrbAssociated) {
  CANYON_REQUIRE_DATA("evo_trajectories");
  const Trajectory ref = read_trajectory(evo_dir() / "fr2_desk_groundtruth.txt", TrajectoryFormat::kTum);
  const Trajectory est = read_trajectory(evo_dir() / "fr2_desk_ORB.txt", TrajectoryFormat::kTum);
  const nlohmann::json expected = reference_results().at("fr2_desk_ORB");
  const Association a = associate(ref.stamps, est.stamps, {0.01, 0.0});
  ASSERT_EQ(a.size(), expected.at("n_matched").get<std::size_t>());
  check_all_metrics(expected, select_poses(ref, a.reference_indices), select_poses(est, a.estimate_indices),
                    "fr2_desk_ORB");
}

}  // namespace
}  // namespace canyon::eval
