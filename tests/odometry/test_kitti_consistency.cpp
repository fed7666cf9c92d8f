// The 8 real KITTI HDL-64E scans have no ground truth; five G-ICP-family libraries agree on them to about a
// centimetre. Each of canyon's methods must lie within 2 cm and 0.1 degrees RMSE, per frame, of the
// component-wise median of those five estimates' relative motions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/io/sequence.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/math/se3.hpp"
#include "core/odometry/run_sequence.hpp"
#include "core/registration/methods.hpp"
#include "tests/support/backends.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

struct Motion {
  Eigen::Vector3d translation, rotation;  // rotation vector, rad
};

std::vector<Motion> relative_motions(const Trajectory& t) {
  std::vector<Motion> out;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const Eigen::Isometry3d d = t.poses[i - 1].inverse() * t.poses[i];
    out.push_back({d.translation(), so3_log(d.linear())});
  }
  return out;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<Motion> peer_median(const std::filesystem::path& dir) {
  std::vector<std::vector<Motion>> peers;
  for (const char* name : {"sgicp", "svgicp", "fgicp", "fvgicp", "pcl_gicp"}) {
    peers.push_back(relative_motions(read_trajectory(dir / (std::string(name) + ".txt"), TrajectoryFormat::kKitti)));
  }
  std::vector<Motion> med(peers[0].size());
  for (std::size_t f = 0; f < med.size(); ++f) {
    for (int a = 0; a < 3; ++a) {
      std::vector<double> t, r;
      for (const auto& p : peers) {
        t.push_back(p[f].translation[a]);
        r.push_back(p[f].rotation[a]);
      }
      med[f].translation[a] = median_of(t);
      med[f].rotation[a] = median_of(r);
    }
  }
  return med;
}

class KittiConsistency : public testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(KittiConsistency, WithinPeerMedian) {
  CANYON_REQUIRE_DATA("kitti_hdl64_seq8");
  const auto [method, backend_name] = GetParam();
  CANYON_TEST_BACKEND(backend, backend_name);
  const auto dir = test::data_dir() / "kitti_hdl64_seq8";
  const Sequence seq = open_sequence(dir);
  ASSERT_EQ(seq.scans.size(), 8u);
  OdometryParams params;
  params.method = method;
  const SequenceRun run = run_sequence(seq, *backend, params);
  const std::vector<Motion> ours = relative_motions(run.trajectory);
  const std::vector<Motion> ref = peer_median(dir / "peer_estimates");
  ASSERT_EQ(ours.size(), ref.size());
  double se_t = 0, se_r = 0;
  for (std::size_t f = 0; f < ours.size(); ++f) {
    const double et = (ours[f].translation - ref[f].translation).norm();
    const double er = (ours[f].rotation - ref[f].rotation).norm() * 180.0 / M_PI;
    std::printf("  frame %zu: %.2f cm %.4f deg (moved %.3f m)\n", f + 1, et * 100, er, ours[f].translation.norm());
    se_t += et * et;
    se_r += er * er;
  }
  const double rmse_t = std::sqrt(se_t / ours.size()), rmse_r = std::sqrt(se_r / ours.size());
  std::printf("%s/%s: RMSE %.2f cm, %.4f deg against the peers' median\n", method.c_str(), backend_name.c_str(),
              rmse_t * 100, rmse_r);
  EXPECT_LT(rmse_t, 0.02);
  EXPECT_LT(rmse_r, 0.1);
}

// Every registered method but point-to-point ICP, whose bias on these scans is above the peers' spread.
std::vector<std::pair<std::string, std::string>> cases() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Method& m : registered_methods()) {
    if (!is_point_wise(m) || m.factor == FactorKind::kPointToPoint) continue;
    for (const auto& b : test::test_backends()) {
      if (runs_on(m, b)) out.emplace_back(m.name, b);
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(MethodsByBackend, KittiConsistency, testing::ValuesIn(cases()), [](const auto& info) {
  return test::identifier(info.param.first + "_" + info.param.second);
});

}  // namespace
}  // namespace canyon
