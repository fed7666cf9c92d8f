#include "tools/sim/scene_builder.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/counter_rng.hpp"
#include "tools/sim/materials.hpp"
#include "tools/sim/mesh_builder.hpp"

namespace canyon::sim {
namespace {

constexpr double kGroundCell = 4.0;
constexpr double kTile = 40.0;

bool visible(const CityRequest& r, double x0, double y0, double x1, double y1) {
  return r.drive->distance_to_rect(x0, y0, x1, y1, kVisibleRadius) < kVisibleRadius;
}

bool blocked(const CityRequest& r, double x0, double y0, double x1, double y1) {
  return r.keep_clear && r.keep_clear->distance_to_rect(x0, y0, x1, y1, r.clearance) < r.clearance;
}

void add_road_surface(StaticScene& scene, const CityRequest& r) {
  const Eigen::Vector4d b = r.drive->bounds(kVisibleRadius);
  StaticMesh& mesh = scene.mesh(PointLabel::kGround);
  for (double y = std::floor(b[1] / kTile) * kTile; y < b[3]; y += kTile) {
    for (double x = std::floor(b[0] / kTile) * kTile; x < b[2]; x += kTile) {
      if (visible(r, x, y, x + kTile, y + kTile))
        add_ground_patch(mesh, r.ground, x, y, x + kTile, y + kTile, 0.0, material::kAsphalt);
    }
  }
}

void add_building(StaticScene& scene, const CityRequest& r, double x0, double y0, double x1, double y1, Random& rng) {
  const PresetParameters& p = *r.preset;
  if (blocked(r, x0, y0, x1, y1)) return;
  const double base = r.ground.lowest_under(x0, y0, x1, y1) - 0.5;
  const double street_level = r.ground.height(0.5 * (x0 + x1), 0.5 * (y0 + y1)) + p.kerb_height;
  // Heights are log-uniform: many low buildings, a few tall ones.
  const double height = p.building_height_min * std::pow(p.building_height_max / p.building_height_min, rng.uniform());
  const float facade = float(rng.uniform(material::kFacadeDarkest, material::kFacadeBrightest));
  StaticMesh& mesh = scene.mesh(PointLabel::kBuilding);
  if (rng.chance(p.tower_chance) && height > 25.0) {
    // A tower set back on a podium.
    const double podium = street_level + rng.uniform(8.0, 15.0);
    add_box(mesh, {x0, y0, base}, {x1, y1, podium}, facade);
    scene.buildings.push_back({x0, y0, x1, y1, podium});
    const double inset_x = rng.uniform(0.1, 0.2) * (x1 - x0), inset_y = rng.uniform(0.1, 0.2) * (y1 - y0);
    add_box(mesh, {x0 + inset_x, y0 + inset_y, podium}, {x1 - inset_x, y1 - inset_y, street_level + height}, facade);
    scene.buildings.push_back({x0 + inset_x, y0 + inset_y, x1 - inset_x, y1 - inset_y, street_level + height});
    return;
  }
  add_box(mesh, {x0, y0, base}, {x1, y1, street_level + height}, facade);
  scene.buildings.push_back({x0, y0, x1, y1, street_level + height});
}

// Lots along one frontage, from `from` to `to` along the side; `place(a, b, depth)` builds one.
template <typename Place>
void fill_frontage(const PresetParameters& p, double from, double to, double max_depth, Random& rng, Place place) {
  double a = from;
  while (a < to - p.lot_width_min) {
    const double b = std::min(to, a + rng.uniform(p.lot_width_min, p.lot_width_max));
    const double depth = std::min(max_depth, rng.uniform(p.building_depth_min, p.building_depth_max));
    if (!rng.chance(p.frontage_gap_chance)) place(a, b, depth);
    a = b;
  }
}

void add_block_buildings(StaticScene& scene, const CityRequest& r, const Block& k, Random& rng) {
  const PresetParameters& p = *r.preset;
  const double x0 = k.x0 + p.sidewalk_width, x1 = k.x1 - p.sidewalk_width;
  const double y0 = k.y0 + p.sidewalk_width, y1 = k.y1 - p.sidewalk_width;
  if (x1 - x0 < 10.0 || y1 - y0 < 10.0) return;
  const double max_depth_y = 0.5 * (y1 - y0), max_depth_x = 0.5 * (x1 - x0);
  // South and north rows take the corners; west and east rows fill between them.
  double south_depth = 0.0, north_depth = 0.0;
  fill_frontage(p, x0, x1, max_depth_y, rng, [&](double a, double b, double d) {
    add_building(scene, r, a, y0, b, y0 + d, rng);
    south_depth = std::max(south_depth, d);
  });
  fill_frontage(p, x0, x1, max_depth_y, rng, [&](double a, double b, double d) {
    add_building(scene, r, a, y1 - d, b, y1, rng);
    north_depth = std::max(north_depth, d);
  });
  const double inner_y0 = y0 + south_depth, inner_y1 = y1 - north_depth;
  fill_frontage(p, inner_y0, inner_y1, max_depth_x, rng,
                [&](double a, double b, double d) { add_building(scene, r, x0, a, x0 + d, b, rng); });
  fill_frontage(p, inner_y0, inner_y1, max_depth_x, rng,
                [&](double a, double b, double d) { add_building(scene, r, x1 - d, a, x1, b, rng); });
}

void add_park_trees(StaticScene& scene, const CityRequest& r, const Block& k, Random& rng) {
  StaticMesh& mesh = scene.mesh(PointLabel::kVegetation);
  for (double y = k.y0 + 8.0; y < k.y1 - 6.0; y += 10.0) {
    for (double x = k.x0 + 8.0; x < k.x1 - 6.0; x += 10.0) {
      const double px = x + rng.uniform(-3.0, 3.0), py = y + rng.uniform(-3.0, 3.0);
      const double crown = rng.uniform(2.0, 4.0), trunk = rng.uniform(2.0, 3.5);
      if (!rng.chance(0.6) || blocked(r, px - crown, py - crown, px + crown, py + crown)) continue;
      const double z = r.ground.height(px, py) + r.preset->kerb_height;
      add_prism(mesh, px, py, z - 0.3, z + trunk, rng.uniform(0.15, 0.3), 6, material::kBark);
      add_ellipsoid(mesh, {px, py, z + trunk + 0.8 * crown}, {crown, crown, 0.9 * crown},
                    float(rng.uniform(material::kFoliageDarkest, material::kFoliageBrightest)));
    }
  }
}

void add_corridor_walls(StaticScene& scene, const CityRequest& r, const Block& k) {
  // One flat wall along the whole street on each side: nothing to pin the motion along it.
  const PresetParameters& p = *r.preset;
  const double depth = 12.0;
  const bool south_of_street = k.y1 <= 0.0;
  const double y0 = south_of_street ? k.y1 - p.sidewalk_width - depth : k.y0 + p.sidewalk_width;
  const double y1 = y0 + depth;
  const double top = p.kerb_height + p.corridor_wall_height;
  add_box(scene.mesh(PointLabel::kBuilding), {k.x0, y0, -0.5}, {k.x1, y1, top}, material::kConcrete);
  scene.buildings.push_back({k.x0, y0, k.x1, y1, top});
}

}  // namespace

StaticScene build_city(const CityRequest& r) {
  StaticScene scene;
  scene.ground = r.ground;
  for (const PointLabel label : {PointLabel::kGround, PointLabel::kBuilding, PointLabel::kVegetation, PointLabel::kPole,
                                 PointLabel::kCar, PointLabel::kStatic}) {
    scene.mesh(label);
  }
  add_road_surface(scene, r);
  for (const Block& block : r.grid->blocks()) {
    if (!visible(r, block.x0, block.y0, block.x1, block.y1)) continue;
    Random rng(hash_key({r.key, 0xb10c, uint64_t(block.i), uint64_t(block.j)}));
    if (!blocked(r, block.x0, block.y0, block.x1, block.y1)) {
      StaticMesh& ground = scene.mesh(PointLabel::kGround);
      add_ground_patch(ground, r.ground, block.x0, block.y0, block.x1, block.y1, r.preset->kerb_height,
                       material::kPavement);
      add_ground_skirt(ground, r.ground, block.x0, block.y0, block.x1, block.y1, r.preset->kerb_height,
                       material::kPavement);
    }
    if (r.preset->corridor) {
      add_corridor_walls(scene, r, block);
      continue;
    }
    if (rng.chance(r.preset->park_chance)) {
      add_park_trees(scene, r, block, rng);
    } else {
      add_block_buildings(scene, r, block, rng);
    }
    add_street_furniture(scene, r, block, hash_key({r.key, 0xf0e1, uint64_t(block.i), uint64_t(block.j)}));
  }
  add_viaducts(scene, r);
  return scene;
}

HeightField preset_ground(const PresetParameters& p, const Eigen::Vector4d& b, uint64_t key) {
  if (p.grade == 0.0 && p.undulation_amplitude == 0.0) return HeightField::flat();
  Random rng(key);
  const double grade_direction = rng.uniform(0.0, 2.0 * M_PI);
  const double wave_direction = rng.uniform(0.0, 2.0 * M_PI), phase = rng.uniform(0.0, 2.0 * M_PI);
  const double k = 2.0 * M_PI / p.undulation_wavelength;
  const auto height = [&](double x, double y) {
    const double along_grade = x * std::cos(grade_direction) + y * std::sin(grade_direction);
    const double along_wave = x * std::cos(wave_direction) + y * std::sin(wave_direction);
    const double across_wave = -x * std::sin(wave_direction) + y * std::cos(wave_direction);
    return p.grade * along_grade +
           p.undulation_amplitude * std::sin(k * along_wave + phase) * std::cos(0.7 * k * across_wave);
  };
  const int nx = int(std::ceil((b[2] - b[0]) / kGroundCell)) + 2, ny = int(std::ceil((b[3] - b[1]) / kGroundCell)) + 2;
  return HeightField({std::floor(b[0] / kGroundCell) * kGroundCell, std::floor(b[1] / kGroundCell) * kGroundCell},
                     kGroundCell, nx, ny, height);
}

HeightField ground_under(const std::vector<Eigen::Vector3d>& positions, double below, const Eigen::Vector4d& b) {
  constexpr double kCell = 10.0;
  const Eigen::Vector2d origin(std::floor(b[0] / kCell) * kCell, std::floor(b[1] / kCell) * kCell);
  const int nx = int(std::ceil((b[2] - origin.x()) / kCell)) + 2, ny = int(std::ceil((b[3] - origin.y()) / kCell)) + 2;
  std::vector<double> sum(std::size_t(nx) * ny, 0.0);
  std::vector<int> count(sum.size(), 0);
  for (const auto& p : positions) {
    const int i = std::clamp(int(std::lround((p.x() - origin.x()) / kCell)), 0, nx - 1);
    const int j = std::clamp(int(std::lround((p.y() - origin.y()) / kCell)), 0, ny - 1);
    sum[std::size_t(j) * nx + i] += p.z() - below;
    ++count[std::size_t(j) * nx + i];
  }
  std::vector<double> h(sum.size(), 0.0);
  std::vector<char> known(sum.size(), 0);
  for (std::size_t n = 0; n < sum.size(); ++n) {
    if (count[n] > 0) {
      h[n] = sum[n] / count[n];
      known[n] = 1;
    }
  }
  // Grow the known heights outwards, each new node the mean of its known neighbours, in a fixed order.
  for (bool grew = true; grew;) {
    grew = false;
    std::vector<char> next = known;
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = std::size_t(j) * nx + i;
        if (known[n]) continue;
        double total = 0.0;
        int neighbours = 0;
        const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int a = i + di[d], c = j + dj[d];
          if (a < 0 || c < 0 || a >= nx || c >= ny || !known[std::size_t(c) * nx + a]) continue;
          total += h[std::size_t(c) * nx + a];
          ++neighbours;
        }
        if (neighbours > 0) {
          h[n] = total / neighbours;
          next[n] = 1;
          grew = true;
        }
      }
    }
    known.swap(next);
  }
  return HeightField(origin, kCell, nx, ny, [&](double x, double y) {
    const int i = std::clamp(int(std::lround((x - origin.x()) / kCell)), 0, nx - 1);
    const int j = std::clamp(int(std::lround((y - origin.y()) / kCell)), 0, ny - 1);
    return h[std::size_t(j) * nx + i];
  });
}

}  // namespace canyon::sim
