// Viaducts: decks above every n-th street, E-W decks on the lower level and N-S decks above them, each a
// concrete slab with parapets on pillars standing in the street's median.
#include <cmath>

#include "tools/sim/materials.hpp"
#include "tools/sim/mesh_builder.hpp"
#include "tools/sim/scene_builder.hpp"

namespace canyon::sim {
namespace {

constexpr double kSegment = 10.0;  // decks follow the grades in pieces this long
constexpr double kPillarSpacing = 30.0;
constexpr double kDeckThickness = 1.2;

// A slab along a street (axis kX: along x at y = line), between along-positions a and b, lateral offsets
// [lo, hi] from the centreline and heights [z_lo, z_hi] above the ground under the centreline.
void add_slab(StaticMesh& mesh, const HeightField& ground, Axis axis, double line, double a, double b, double lo,
              double hi, double z_lo, double z_hi) {
  const auto point = [&](double along, double lateral, double lift) {
    const double x = axis == Axis::kX ? along : line + lateral;
    const double y = axis == Axis::kX ? line + lateral : along;
    const double h = axis == Axis::kX ? ground.height(along, line) : ground.height(line, along);
    return Eigen::Vector3d(x, y, h + lift);
  };
  const Eigen::Vector3d c[8] = {point(a, lo, z_lo), point(b, lo, z_lo), point(b, hi, z_lo), point(a, hi, z_lo),
                                point(a, lo, z_hi), point(b, lo, z_hi), point(b, hi, z_hi), point(a, hi, z_hi)};
  const int faces[6][4] = {{4, 5, 6, 7}, {0, 3, 2, 1}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& f : faces) add_quad(mesh, c[f[0]], c[f[1]], c[f[2]], c[f[3]], material::kConcrete);
}

// Is a pillar at `along` inside a junction with one of the crossing streets?
bool in_junction(const std::vector<double>& crossings, double along, double half_width) {
  for (const double c : crossings) {
    if (std::abs(along - c) < half_width + 3.0) return true;
  }
  return false;
}

void add_deck(StaticScene& scene, const CityRequest& r, Axis axis, double line, double level,
              const std::vector<double>& crossings, double from, double to) {
  const StreetGrid& grid = *r.grid;
  const double half = grid.half_width - 0.5;
  StaticMesh& mesh = scene.mesh(PointLabel::kStatic);
  for (double a = from; a < to; a += kSegment) {
    const double b = std::min(a + kSegment, to);
    const double mid = 0.5 * (a + b);
    const Eigen::Vector2d centre = axis == Axis::kX ? Eigen::Vector2d(mid, line) : Eigen::Vector2d(line, mid);
    if (r.drive->distance_to(centre, kVisibleRadius) >= kVisibleRadius) continue;
    add_slab(mesh, r.ground, axis, line, a, b, -half, half, level - kDeckThickness, level);
    add_slab(mesh, r.ground, axis, line, a, b, -half, -half + 0.3, level, level + 1.1);
    add_slab(mesh, r.ground, axis, line, a, b, half - 0.3, half, level, level + 1.1);
  }
  for (double s = std::ceil(from / kPillarSpacing) * kPillarSpacing; s < to; s += kPillarSpacing) {
    const Eigen::Vector2d at = axis == Axis::kX ? Eigen::Vector2d(s, line) : Eigen::Vector2d(line, s);
    if (in_junction(crossings, s, grid.half_width) || r.drive->distance_to(at, kVisibleRadius) >= kVisibleRadius)
      continue;
    if (r.keep_clear && r.keep_clear->distance_to(at, r.clearance) < r.clearance) continue;
    add_slab(mesh, r.ground, axis, line, s - 0.6, s + 0.6, -0.6, 0.6, -0.3, level - kDeckThickness);
  }
}

}  // namespace

bool carries_deck(const StreetGrid& grid, Axis axis, int index, int interval) {
  if (interval <= 0) return false;
  const std::vector<double>& lines = axis == Axis::kX ? grid.y_lines : grid.x_lines;
  // Count from the street through the origin, so the drive starts under a deck.
  int zero = 0;
  for (int k = 0; k < int(lines.size()); ++k) {
    if (std::abs(lines[k]) < std::abs(lines[zero])) zero = k;
  }
  return (index - zero) % interval == 0;
}

void add_viaducts(StaticScene& scene, const CityRequest& r) {
  const PresetParameters& p = *r.preset;
  const StreetGrid& grid = *r.grid;
  if (p.viaduct_street_interval <= 0) return;
  for (int j = 0; j < grid.ny(); ++j) {
    if (carries_deck(grid, Axis::kX, j, p.viaduct_street_interval)) {
      add_deck(scene, r, Axis::kX, grid.y_lines[j], p.viaduct_levels[0], grid.x_lines, grid.x_lines.front(),
               grid.x_lines.back());
    }
  }
  for (int i = 0; i < grid.nx(); ++i) {
    if (carries_deck(grid, Axis::kY, i, p.viaduct_street_interval)) {
      add_deck(scene, r, Axis::kY, grid.x_lines[i], p.viaduct_levels[1], grid.y_lines, grid.y_lines.front(),
               grid.y_lines.back());
    }
  }
}

}  // namespace canyon::sim
