#include "core/mapping/keyframe_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace canyon::mapping {

bool KeyframeMap::add(const Eigen::Isometry3d& T_world_sensor, std::vector<Vec3f> corners,
                      std::vector<Vec3f> surfaces) {
  const Eigen::Vector3d position = T_world_sensor.translation();
  if (!keyframes_.empty() && (position - keyframes_.back().position).norm() < params_.keyframe_distance) return false;
  keyframes_.push_back({position, std::move(corners), std::move(surfaces)});
  return true;
}

std::vector<std::size_t> KeyframeMap::surrounding(const Eigen::Vector3d& position) const {
  // Ordered by voxel key so that the local map does not depend on hashing.
  std::map<std::tuple<int64_t, int64_t, int64_t>, std::pair<double, int>> voxels;  // index sum, count
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    const Eigen::Vector3d& p = keyframes_[i].position;
    if ((p - position).norm() > params_.radius) continue;
    const auto key = std::make_tuple(int64_t(std::floor(p.x() / params_.pose_leaf)),
                                     int64_t(std::floor(p.y() / params_.pose_leaf)),
                                     int64_t(std::floor(p.z() / params_.pose_leaf)));
    auto& [sum, count] = voxels[key];
    sum += double(i);
    ++count;
  }
  std::vector<std::size_t> out;
  for (const auto& [key, v] : voxels) out.push_back(std::size_t(v.first / v.second));
  return out;
}

void KeyframeMap::local_map(const Eigen::Vector3d& position, std::vector<Vec3f>& corners,
                            std::vector<Vec3f>& surfaces) const {
  corners.clear();
  surfaces.clear();
  for (const std::size_t i : surrounding(position)) {
    corners.insert(corners.end(), keyframes_[i].corners.begin(), keyframes_[i].corners.end());
    surfaces.insert(surfaces.end(), keyframes_[i].surfaces.begin(), keyframes_[i].surfaces.end());
  }
}

}  // namespace canyon::mapping
