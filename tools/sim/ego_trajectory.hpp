#pragma once
// The sensor's motion, T_world_sensor(t), continuous in time: the ego agent of the traffic simulation
// with the sensor on its roof, or a given KITTI/TUM trajectory interpolated between its poses.
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>

#include "core/types/trajectory.hpp"
#include "tools/sim/traffic.hpp"

namespace canyon::sim {

// A LiDAR on a car roof (KITTI's sits 1.73 m above the road).
constexpr double kSensorMountHeight = 1.8;

class EgoTrajectory {
 public:
  virtual ~EgoTrajectory() = default;
  virtual Eigen::Isometry3d pose(double t) const = 0;
};

class AgentEgo : public EgoTrajectory {
 public:
  AgentEgo(const Traffic& traffic, std::size_t agent) : traffic_(traffic), agent_(agent) {}
  Eigen::Isometry3d pose(double t) const override;

 private:
  const Traffic& traffic_;
  std::size_t agent_;
};

// Positions by cubic Hermite interpolation with Catmull-Rom tangents (a continuous velocity), rotations by
// slerp; exactly the given poses at the given stamps.
class InterpolatedEgo : public EgoTrajectory {
 public:
  explicit InterpolatedEgo(Trajectory samples);
  Eigen::Isometry3d pose(double t) const override;
  const Trajectory& samples() const { return samples_; }

 private:
  Eigen::Vector3d tangent(std::size_t i) const;
  Trajectory samples_;
};

// Reads a KITTI (12 numbers a line) or TUM (8) trajectory, telling them apart by the first pose line.
// KITTI poses get stamps index * period. With `calibration` (a KITTI calib Tr, camera-frame poses) the
// poses are moved into the LiDAR frame, T_velo_i = Tr^-1 * P_i * Tr. Throws InputError on any problem.
Trajectory read_ego_trajectory(const std::filesystem::path& path,
                               const std::optional<std::filesystem::path>& calibration, double period);

}  // namespace canyon::sim
