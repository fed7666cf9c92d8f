#pragma once
// Spinning multi-beam LiDARs as their data sheets describe them: laser elevations, the firing schedule
// inside one firing sequence, the sequence period, rotation rate and direction, range limits and noise.
//
// Conventions of the Velodyne driver, which the simulated scans follow: x forward, y left, z up; the
// azimuth is counted clockwise seen from above, starting forward, so a laser at azimuth az points along
// (cos el cos az, -cos el sin az, sin el); a sweep starts when the azimuth wraps through 0 (the head faces
// forward); ring = elevation rank, 0 = lowest.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace canyon::sim {

struct Laser {
  double elevation_deg = 0.0;
  double firing_offset_s = 0.0;  // from the start of its firing sequence
  uint16_t ring = 0;
};

struct SensorModel {
  std::string name;
  std::vector<Laser> lasers;       // in firing order within one sequence
  double sequence_period_s = 0.0;  // every laser fires once per sequence
  double rotation_hz = 10.0;
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  // Apparent reflectivity still detected at max_range_m; darker targets are seen out to
  // max_range_m * sqrt(reflectivity / this), the 1/r^2 law of the return energy.
  double reflectivity_at_max_range = 0.0;
  double range_noise_sigma_m = 0.0;

  double sweep_period_s() const { return 1.0 / rotation_hz; }
  // Whole firing sequences in one sweep: the sweep ends before the head returns to azimuth 0.
  int sequences_per_sweep() const;
  // Azimuth (radians, clockwise from forward) at `t` seconds from the sweep start.
  double azimuth_at(double t) const { return 2.0 * M_PI * rotation_hz * t; }
  // Time of laser `laser` (index into lasers) in sequence `sequence`, from the sweep start.
  double firing_time(int sequence, int laser) const {
    return sequence * sequence_period_s + lasers[laser].firing_offset_s;
  }
  // The farthest range at which a target of this reflectivity x cos(incidence) still returns.
  double detection_range(double apparent_reflectivity) const;
  std::size_t ring_count() const { return lasers.size(); }
};

// Unit direction in the sensor frame for an elevation and a clockwise azimuth (radians).
Eigen::Vector3d beam_direction(double elevation_rad, double azimuth_rad);

SensorModel hdl32e();
SensorModel vlp16();
SensorModel hdl64e();
// "hdl32e", "vlp16" or "hdl64e"; throws InputError naming the choices otherwise.
SensorModel sensor_by_name(const std::string& name);

}  // namespace canyon::sim
