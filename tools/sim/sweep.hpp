#pragma once
// One sweep of a spinning LiDAR through the scene: every laser of every firing sequence is cast from
// where the sensor is at that laser's firing time, against the static city and the traffic as it is at
// that time, and returns (or not) by its range, the target's reflectivity and the angle of incidence.
//
// Points are in the sensor frame at their own firing time, as a real driver reports them (so a moving
// sensor yields a distorted scan); `time` is seconds from the sweep start (the scan's stamp). Without
// distortion the sensor and the traffic stay where they are at the sweep start. `moving` marks points on
// traffic (vehicles and pedestrians, also while they wait at a light); parked cars are static. Range
// noise is Gaussian, truncated at 3 sigma.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "tools/sim/ego_trajectory.hpp"
#include "tools/sim/ray_caster.hpp"
#include "tools/sim/sensor_model.hpp"
#include "tools/sim/traffic.hpp"

namespace canyon::sim {

class SweepSimulator {
 public:
  // `traffic` may be null (a scene without moving bodies). Agents flagged ego are never cast.
  SweepSimulator(const SensorModel& sensor, const RayCaster& caster, const EgoTrajectory& ego, const Traffic* traffic,
                 uint64_t seed, bool distortion);

  // Fields: x y z intensity ring time label moving, in firing order (sequence, then laser).
  // `alongside` (if any) runs on one of the casting threads while the others cast (writing the previous
  // scan, say): the work shares the threads instead of competing with them. Its exception is rethrown.
  PointCloud simulate(uint64_t frame, double stamp, const std::function<void()>& alongside = {});

 private:
  struct Candidate {
    std::size_t agent;
    Eigen::Vector3d centre;  // a sphere holding the body throughout the sweep
    double radius;
  };
  // The bodies within range during a sweep, and for each degree of azimuth those that may cross it.
  struct MovingCandidates {
    std::vector<Candidate> bodies;
    std::array<std::vector<uint32_t>, 360> by_azimuth;
  };
  struct Sample {
    Vec3f point;
    float intensity;
    uint8_t label;
    uint8_t moving;
    bool valid;
  };

  // From the sensor's poses at the sweep's start and end.
  MovingCandidates moving_candidates(const Eigen::Isometry3d& first, const Eigen::Isometry3d& last, double stamp) const;
  PlacedBody place(const Candidate& c, double t) const;
  void fire_sequence(int q, uint64_t frame, double stamp, const Eigen::Isometry3d& pose,
                     const Eigen::Isometry3d& next_pose, const MovingCandidates& candidates);

  const SensorModel& sensor_;
  const RayCaster& caster_;
  const EgoTrajectory& ego_;
  const Traffic* traffic_;
  uint64_t seed_;
  bool distortion_;
  int sequences_;
  std::vector<Eigen::Vector3f> directions_;  // sensor frame, [sequence * lasers + laser]
  std::vector<Sample> samples_;              // same indexing
};

}  // namespace canyon::sim
