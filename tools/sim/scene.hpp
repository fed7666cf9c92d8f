#pragma once
// What the sensor sees: static geometry as triangle meshes (one per class label, with a reflectivity per
// triangle), the buildings again as boxes for the skyline factor, and the shapes of the moving bodies
// whose motion the traffic holds.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "tools/sim/height_field.hpp"

namespace canyon::sim {

struct StaticMesh {
  PointLabel label = PointLabel::kStatic;
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<float> reflectivity;  // one per triangle, 0..1
};

// An axis-aligned building volume (a tower on a podium is two of these).
struct BuildingBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double z_top = 0;
};

// A box in a body's frame (x forward, y left, z up from the ground contact point).
struct BoxPart {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Vector3f half_extent = Eigen::Vector3f::Zero();
};

struct BodyShape {
  std::vector<BoxPart> parts;
  PointLabel label = PointLabel::kCar;
  float reflectivity = 0.2f;
  float length = 0.0f;           // along x, for gaps in traffic
  float bounding_radius = 0.0f;  // around the body frame's origin
};

BodyShape car_shape(float reflectivity);
BodyShape bus_shape();
BodyShape truck_shape();
BodyShape pedestrian_shape();

struct StaticScene {
  std::vector<StaticMesh> meshes;  // one per label
  std::vector<BuildingBox> buildings;
  HeightField ground;

  // The mesh of `label`, created on first use (which moves the others: take references after creating).
  StaticMesh& mesh(PointLabel label);
  std::size_t triangle_count() const;
};

}  // namespace canyon::sim
