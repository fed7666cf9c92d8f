#include "tools/sim/ego_trajectory.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"

namespace canyon::sim {

Eigen::Isometry3d AgentEgo::pose(double t) const {
  Eigen::Isometry3d T = traffic_.pose(agent_, t);
  T.translation() += kSensorMountHeight * T.linear().col(2);
  return T;
}

InterpolatedEgo::InterpolatedEgo(Trajectory samples) : samples_(std::move(samples)) {
  if (samples_.size() < 2) throw InputError("a trajectory to drive along needs at least 2 poses");
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    if (!(samples_.stamps[i] > samples_.stamps[i - 1])) {
      throw InputError("trajectory stamps must increase (pose " + std::to_string(i) + ")");
    }
  }
}

// Catmull-Rom: the secant through the neighbours, per second; one-sided at the ends.
Eigen::Vector3d InterpolatedEgo::tangent(std::size_t i) const {
  const std::size_t lo = i == 0 ? 0 : i - 1;
  const std::size_t hi = std::min(i + 1, samples_.size() - 1);
  return (samples_.poses[hi].translation() - samples_.poses[lo].translation()) /
         (samples_.stamps[hi] - samples_.stamps[lo]);
}

Eigen::Isometry3d InterpolatedEgo::pose(double t) const {
  const auto& stamps = samples_.stamps;
  const std::size_t i = std::size_t(std::clamp<std::ptrdiff_t>(
      std::upper_bound(stamps.begin(), stamps.end(), t) - stamps.begin() - 1, 0, std::ptrdiff_t(stamps.size()) - 2));
  const double h = stamps[i + 1] - stamps[i];
  const double u = std::clamp((t - stamps[i]) / h, 0.0, 1.0);
  const Eigen::Isometry3d& A = samples_.poses[i];
  const Eigen::Isometry3d& B = samples_.poses[i + 1];
  const double u2 = u * u, u3 = u2 * u;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = (2 * u3 - 3 * u2 + 1) * A.translation() + (u3 - 2 * u2 + u) * h * tangent(i) +
                    (-2 * u3 + 3 * u2) * B.translation() + (u3 - u2) * h * tangent(i + 1);
  T.linear() = Eigen::Quaterniond(A.linear()).slerp(u, Eigen::Quaterniond(B.linear())).toRotationMatrix();
  return T;
}

Trajectory read_ego_trajectory(const std::filesystem::path& path,
                               const std::optional<std::filesystem::path>& calibration, double period) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open the trajectory");
  std::string line;
  int numbers = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    double value;
    while (words >> value) ++numbers;
    if (numbers > 0) break;
  }
  if (numbers != 12 && numbers != 8) {
    throw InputError(path.string() + ": neither KITTI (12 numbers a line) nor TUM (8) trajectory");
  }
  const bool kitti = numbers == 12;
  Trajectory trajectory = read_trajectory(path, kitti ? TrajectoryFormat::kKitti : TrajectoryFormat::kTum);
  if (kitti) {
    for (std::size_t i = 0; i < trajectory.size(); ++i) trajectory.stamps[i] = double(i) * period;
  }
  if (calibration) {
    const Eigen::Isometry3d Tr = read_kitti_calibration(*calibration);
    for (auto& pose : trajectory.poses) pose = Tr.inverse() * pose * Tr;
  }
  return trajectory;
}

}  // namespace canyon::sim
