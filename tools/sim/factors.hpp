#pragma once
// The three per-frame factors the benchmark paper blames for odometry failures, from the ground truth,
// the scan and the city: ego motion between frames (Eq. 33), moving objects (Eq. 34) and tall buildings
// (Eq. 35).
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "tools/sim/scene.hpp"

namespace canyon::sim {

// Eq. 33: the norm of the se(3) logarithm of T_k^-1 T_k+1, tangent (omega, rho) with rho = V^-1 t.
double motion_difference(const Eigen::Isometry3d& T_k, const Eigen::Isometry3d& T_next);

// Eq. 34: the share of the scan's points that lie on moving objects.
double moving_share(const PointCloud& cloud);

constexpr double kSkylineRange = 100.0;

// For each whole degree of azimuth (counter-clockwise from the world's +x), the elevation in degrees of
// the building skyline seen from `sensor`: the highest angle above the horizontal at which a building
// whose near face lies within `range` rises, 0 where none does (or none rises above the sensor).
std::array<double, 360> skyline_elevations(const std::vector<BuildingBox>& buildings, const Eigen::Vector3d& sensor,
                                           double range = kSkylineRange);

// Eq. 35: the mean of skyline_elevations over the 360 azimuths, degrees.
double mask_elevation_deg(const std::vector<BuildingBox>& buildings, const Eigen::Vector3d& sensor,
                          double range = kSkylineRange);

}  // namespace canyon::sim
