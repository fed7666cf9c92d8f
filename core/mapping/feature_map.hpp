#pragma once
// The scan-to-map model of the LOAM family (shared/docs/loam-family.md, C.3 and C.4): corner and surface
// points in world coordinates, each class voxel-filtered at its own leaf, searched for the k nearest points
// within a radius (LOAM's 5 neighbours with the 5th closer than 1 m).
//
// The originals keep PCL clouds per 50 m cube (loam_velodyne, A-LOAM) or one cropped cloud (F-LOAM), re-run
// a voxel grid over them after each insertion and rebuild a k-d tree over the sub-map every frame. Here a
// leaf voxel holds one point, the mean of what fell in it, exactly what PCL's VoxelGrid leaves after
// re-filtering; leaves sit in coarse cells at least `radius` wide, so a radius search visits 27 cells and
// finds the same neighbours as the k-d tree without any rebuild.
//
// Which points are visible to a search (the sub-map) is set by set_window():
//   kCubes: 50 m cubes around the sensor's cube, half-extents (2,2,2) for loam_velodyne's 5x5x5 and
//           (2,2,1) for A-LOAM's 5x5x3 (x, y, z of the LiDAR frame: z is up); with fov_test (loam_velodyne)
//           a cube counts only if one of its corners lies within +-60 degrees of the horizontal seen from
//           the sensor (the law-of-cosines test with a point 10 m up the sensor's z axis). Cubes are never
//           dropped (loam_velodyne and A-LOAM forget cubes that fall off their 21-cube grid, 500 m away), and
//           every insertion merges at once (they re-filter a cube only when it is next in the window).
//   kBox:   F-LOAM: every point within +-box_half of the sensor on each axis; insert() first crops the map to
//           that box around the pose it is given (points outside are deleted for good).
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/math/vec.hpp"

namespace canyon::mapping {

enum class MapWindow { kCubes, kBox };

struct FeatureMapParams {
  float corner_leaf = 0.2f;
  float surface_leaf = 0.4f;
  MapWindow window = MapWindow::kCubes;
  float cube = 50.0f;           // kCubes: cube edge (m); cube i spans [i*cube - cube/2, i*cube + cube/2)
  int half_extent[3] = {2, 2, 2};
  bool fov_test = false;
  float box_half = 100.0f;      // kBox
  float radius = 1.0f;          // the largest search radius (LOAM: sqrt of the 1.0 m^2 gate)
};

enum class FeatureClass { kCorner = 0, kSurface = 1 };

class FeatureMap {
 public:
  explicit FeatureMap(const FeatureMapParams& params);
  ~FeatureMap();
  FeatureMap(FeatureMap&&) noexcept;
  FeatureMap& operator=(FeatureMap&&) noexcept;

  // Adds world-frame points of one class. A point falling in an occupied leaf replaces the leaf's point by the
  // mean of the old point and every new point in that leaf (PCL's VoxelGrid over the old and new points);
  // points in empty leaves are averaged per leaf. kBox: crops to the box around T_world_sensor first (new
  // points outside it are dropped too, as F-LOAM crops after appending). The two classes may be filled at the
  // same time, by two threads; nothing else may use the map during an insert.
  void insert(FeatureClass cls, const std::vector<Vec3f>& world_points, const Eigen::Isometry3d& T_world_sensor);

  // Selects the sub-map around the sensor; searches and window_size() see only it. Cheap: no copy. Until the
  // first call the window is empty.
  void set_window(const Eigen::Isometry3d& T_world_sensor);

  // The k nearest points of `cls` in the window closer than sqrt(max_squared_distance) to q (strictly, as
  // LOAM's "5th neighbour < 1.0 m^2"), nearest first (ties broken by coordinates, so the result does not
  // depend on threads or insertion history beyond the map's content); returns how many were found (<= k).
  // max_squared_distance must not exceed radius^2 (std::invalid_argument). Thread-safe for concurrent calls.
  int nearest(FeatureClass cls, Vec3f q, int k, float max_squared_distance, Vec3f* points,
              float* squared_distances) const;

  // Every point of `cls` in the window closer than sqrt(max_squared_distance) to q, in no particular order,
  // into `out` (cleared first); any radius. Thread-safe for concurrent calls.
  void within(FeatureClass cls, Vec3f q, float max_squared_distance, std::vector<Vec3f>& out) const;

  std::size_t window_size(FeatureClass cls) const;  // points in the current window
  std::size_t size(FeatureClass cls) const;         // points in the whole map
  // Every point of the class (for pictures and tests), in a fixed order.
  std::vector<Vec3f> points(FeatureClass cls) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The k nearest of `points` closer than sqrt(max_squared_distance) to q, in nearest()'s order (distance, then
// coordinates): the points within() gathered around a nearby centre give the same answer as nearest().
int nearest_among(const std::vector<Vec3f>& points, Vec3f q, int k, float max_squared_distance, Vec3f* out,
                  float* squared_distances);

}  // namespace canyon::mapping
