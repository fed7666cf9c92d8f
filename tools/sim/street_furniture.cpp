// Street furniture along a block's kerbs: trees and street lights on the sidewalk, traffic-light poles at
// the corners and parked cars in the parking lanes.
#include <cmath>

#include "tools/sim/counter_rng.hpp"
#include "tools/sim/materials.hpp"
#include "tools/sim/mesh_builder.hpp"
#include "tools/sim/scene_builder.hpp"

namespace canyon::sim {
namespace {

constexpr double kCornerClearance = 5.0;  // keep the junction corners free

// One kerb of a block: a point on it at distance u along it, and the direction into the street.
struct Kerb {
  Eigen::Vector2d start;
  Eigen::Vector2d along;
  Eigen::Vector2d outward;  // towards the street
  double length;

  Eigen::Vector2d at(double u, double into_sidewalk) const { return start + u * along - into_sidewalk * outward; }
};

std::vector<Kerb> kerbs_of(const Block& k) {
  return {{{k.x0, k.y0}, {1, 0}, {0, -1}, k.x1 - k.x0},
          {{k.x0, k.y1}, {1, 0}, {0, 1}, k.x1 - k.x0},
          {{k.x0, k.y0}, {0, 1}, {-1, 0}, k.y1 - k.y0},
          {{k.x1, k.y0}, {0, 1}, {1, 0}, k.y1 - k.y0}};
}

bool blocked(const CityRequest& r, const Eigen::Vector2d& p, double radius) {
  return r.keep_clear && r.keep_clear->distance_to(p, r.clearance + radius) < r.clearance + radius;
}

void add_tree(StaticScene& scene, const CityRequest& r, const Eigen::Vector2d& p, Random& rng) {
  const double crown = rng.uniform(1.8, 3.2), trunk = rng.uniform(2.2, 3.5);
  const double z = r.ground.height(p.x(), p.y()) + r.preset->kerb_height;
  StaticMesh& mesh = scene.mesh(PointLabel::kVegetation);
  add_prism(mesh, p.x(), p.y(), z - 0.3, z + trunk, rng.uniform(0.12, 0.25), 6, material::kBark);
  add_ellipsoid(mesh, {p.x(), p.y(), z + trunk + 0.8 * crown}, {crown, crown, 0.85 * crown},
                float(rng.uniform(material::kFoliageDarkest, material::kFoliageBrightest)));
}

void add_street_light(StaticScene& scene, const CityRequest& r, const Kerb& kerb, const Eigen::Vector2d& p) {
  const double z = r.ground.height(p.x(), p.y()) + r.preset->kerb_height;
  const double top = z + 8.0;
  StaticMesh& mesh = scene.mesh(PointLabel::kPole);
  add_prism(mesh, p.x(), p.y(), z - 0.3, top, 0.1, 8, material::kMetal);
  // The arm reaches 1.5 m over the road.
  const Eigen::Vector2d tip = p + 1.5 * kerb.outward;
  const Eigen::Vector2d lo = p.cwiseMin(tip) - Eigen::Vector2d(0.08, 0.08),
                        hi = p.cwiseMax(tip) + Eigen::Vector2d(0.08, 0.08);
  add_box(mesh, {lo.x(), lo.y(), top - 0.25}, {hi.x(), hi.y(), top}, material::kMetal);
}

void add_traffic_light(StaticScene& scene, const CityRequest& r, const Eigen::Vector2d& p) {
  const double z = r.ground.height(p.x(), p.y()) + r.preset->kerb_height;
  StaticMesh& mesh = scene.mesh(PointLabel::kPole);
  add_prism(mesh, p.x(), p.y(), z - 0.3, z + 4.5, 0.12, 8, material::kMetal);
  add_box(mesh, {p.x() - 0.2, p.y() - 0.2, z + 4.5}, {p.x() + 0.2, p.y() + 0.2, z + 5.5}, material::kSignalHead);
}

void add_parked_car(StaticScene& scene, const CityRequest& r, const Kerb& kerb, double u, Random& rng) {
  const double lateral = 0.5 * r.grid->parking_width;
  const Eigen::Vector2d c = kerb.at(u, -lateral);
  const float paint = float(rng.uniform(material::kPaintDarkest, material::kPaintBrightest));
  const bool along_x = kerb.along.x() != 0.0;
  const double z = r.ground.lowest_under(c.x() - 2.25, c.y() - 2.25, c.x() + 2.25, c.y() + 2.25);
  const auto part = [&](double half_length, double half_width, double z0, double z1, double shift) {
    const Eigen::Vector2d centre = c + shift * kerb.along;
    const Eigen::Vector2d half =
        along_x ? Eigen::Vector2d(half_length, half_width) : Eigen::Vector2d(half_width, half_length);
    add_box(scene.mesh(PointLabel::kCar), {centre.x() - half.x(), centre.y() - half.y(), z + z0},
            {centre.x() + half.x(), centre.y() + half.y(), z + z1}, paint);
  };
  // The shape of car_shape(): a body and a cabin set back from the bonnet.
  const double facing = rng.chance(0.5) ? 1.0 : -1.0;
  part(2.25, 0.9, 0.3, 1.0, 0.0);
  part(1.2, 0.8, 1.0, 1.5, -0.3 * facing);
}

}  // namespace

void add_street_furniture(StaticScene& scene, const CityRequest& r, const Block& block, uint64_t key) {
  const PresetParameters& p = *r.preset;
  Random rng(key);
  for (const Kerb& kerb : kerbs_of(block)) {
    const double usable = kerb.length - 2 * kCornerClearance;
    if (usable <= 0) continue;
    if (p.tree_spacing > 0) {
      for (double u = kCornerClearance + 0.5 * p.tree_spacing; u < kerb.length - kCornerClearance;
           u += p.tree_spacing) {
        const Eigen::Vector2d at = kerb.at(u + rng.uniform(-0.15, 0.15) * p.tree_spacing, 1.8);
        if (!blocked(r, at, 3.0)) add_tree(scene, r, at, rng);
      }
    }
    if (p.pole_spacing > 0) {
      for (double u = kCornerClearance + 0.25 * p.pole_spacing; u < kerb.length - kCornerClearance;
           u += p.pole_spacing) {
        const Eigen::Vector2d at = kerb.at(u, 0.5);
        if (!blocked(r, at, 1.5)) add_street_light(scene, r, kerb, at);
      }
    }
    if (p.parking_lanes && p.parked_car_chance > 0) {
      constexpr double kSlot = 6.0;
      for (double u = kCornerClearance + 4.0 + 0.5 * kSlot; u < kerb.length - kCornerClearance - 4.0; u += kSlot) {
        const bool parked = rng.chance(p.parked_car_chance);
        if (parked && !blocked(r, kerb.at(u, -0.5 * r.grid->parking_width), 2.5))
          add_parked_car(scene, r, kerb, u, rng);
      }
    }
  }
  const double inset = 1.0;
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(block.x0 + inset, block.y0 + inset), Eigen::Vector2d(block.x1 - inset, block.y0 + inset),
        Eigen::Vector2d(block.x0 + inset, block.y1 - inset), Eigen::Vector2d(block.x1 - inset, block.y1 - inset)}) {
    if (!blocked(r, corner, 0.5)) add_traffic_light(scene, r, corner);
  }
}

}  // namespace canyon::sim
