#pragma once
// LeGO-LOAM's map (shared/docs/loam-family.md C.4, [LG] mapOptmization.cpp): keyframes, each the frame's
// corner and surface (plus outlier) points in world coordinates, added once the sensor has moved 0.3 m
// since the last one. A mapping run takes the keyframes within 50 m of the sensor, thinned by a 1 m voxel
// grid on their positions, and merges their clouds into the local map.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "core/math/vec.hpp"

namespace canyon::mapping {

struct KeyframeMapParams {
  double keyframe_distance = 0.3;  // m between keyframes
  double radius = 50.0;            // surroundingKeyframeSearchRadius
  double pose_leaf = 1.0;          // the voxel grid on keyframe positions
};

class KeyframeMap {
 public:
  explicit KeyframeMap(const KeyframeMapParams& params) : params_(params) {}

  // Adds the frame as a keyframe when it lies keyframe_distance from the last one (or is the first);
  // returns whether it did.
  bool add(const Eigen::Isometry3d& T_world_sensor, std::vector<Vec3f> corners, std::vector<Vec3f> surfaces);

  // The local map around `position`: the clouds of the surrounding keyframes, concatenated.
  void local_map(const Eigen::Vector3d& position, std::vector<Vec3f>& corners, std::vector<Vec3f>& surfaces) const;

  // The surrounding keyframes' indices: within the radius, one per 1 m voxel of positions. LeGO-LOAM's voxel
  // grid averages the index it carries in `intensity`, then truncates it: the keyframe nearest the mean.
  std::vector<std::size_t> surrounding(const Eigen::Vector3d& position) const;

  std::size_t size() const { return keyframes_.size(); }

 private:
  struct Keyframe {
    Eigen::Vector3d position;
    std::vector<Vec3f> corners, surfaces;
  };
  KeyframeMapParams params_;
  std::vector<Keyframe> keyframes_;
};

}  // namespace canyon::mapping
