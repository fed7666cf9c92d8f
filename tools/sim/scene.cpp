#include "tools/sim/scene.hpp"

#include <algorithm>

#include "tools/sim/materials.hpp"

namespace canyon::sim {
namespace {

BoxPart part(float x0, float x1, float half_width, float z0, float z1) {
  return {{0.5f * (x0 + x1), 0.0f, 0.5f * (z0 + z1)}, {0.5f * (x1 - x0), half_width, 0.5f * (z1 - z0)}};
}

BodyShape finish(BodyShape shape) {
  float x_min = 0, x_max = 0, r2 = 0;
  for (const BoxPart& p : shape.parts) {
    x_min = std::min(x_min, p.center.x() - p.half_extent.x());
    x_max = std::max(x_max, p.center.x() + p.half_extent.x());
    r2 = std::max(r2, (p.center.cwiseAbs() + p.half_extent).squaredNorm());
  }
  shape.length = x_max - x_min;
  shape.bounding_radius = std::sqrt(r2);
  return shape;
}

}  // namespace

// Dimensions of typical vehicles: a 4.5 m saloon, a 12 m city bus, a 9.5 m box truck.
BodyShape car_shape(float reflectivity) {
  return finish(
      {{part(-2.25f, 2.25f, 0.9f, 0.3f, 1.0f), part(-1.5f, 0.9f, 0.8f, 1.0f, 1.5f)}, PointLabel::kCar, reflectivity});
}

BodyShape bus_shape() { return finish({{part(-6.0f, 6.0f, 1.275f, 0.35f, 3.2f)}, PointLabel::kBus, material::kBus}); }

BodyShape truck_shape() {
  return finish({{part(2.45f, 4.75f, 1.25f, 0.5f, 3.0f), part(-4.75f, 2.25f, 1.25f, 0.9f, 3.9f)},
                 PointLabel::kTruck,
                 material::kTruck});
}

BodyShape pedestrian_shape() {
  return finish({{part(-0.25f, 0.25f, 0.3f, 0.0f, 1.75f)}, PointLabel::kPedestrian, material::kClothing});
}

StaticMesh& StaticScene::mesh(PointLabel label) {
  for (StaticMesh& m : meshes) {
    if (m.label == label) return m;
  }
  meshes.push_back(StaticMesh{});
  meshes.back().label = label;
  return meshes.back();
}

std::size_t StaticScene::triangle_count() const {
  std::size_t n = 0;
  for (const StaticMesh& m : meshes) n += m.triangles.size();
  return n;
}

}  // namespace canyon::sim
