#include "tools/sim/mesh_builder.hpp"

#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace canyon::sim {
namespace {

uint32_t add_vertex(StaticMesh& mesh, const Eigen::Vector3d& v) {
  mesh.vertices.push_back(v.cast<float>());
  return uint32_t(mesh.vertices.size() - 1);
}

void add_face(StaticMesh& mesh, uint32_t a, uint32_t b, uint32_t c, float reflectivity) {
  mesh.triangles.push_back({a, b, c});
  mesh.reflectivity.push_back(reflectivity);
}

// A vertical strip along the ground from p to q (at the given cuts), between the ground and `lift`.
void add_skirt_side(StaticMesh& mesh, const HeightField& ground, const std::vector<Eigen::Vector2d>& points,
                    double lift, float reflectivity) {
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Eigen::Vector2d& a = points[k];
    const Eigen::Vector2d& b = points[k + 1];
    const double ha = ground.height(a.x(), a.y()), hb = ground.height(b.x(), b.y());
    add_quad(mesh, {a.x(), a.y(), ha}, {b.x(), b.y(), hb}, {b.x(), b.y(), hb + lift}, {a.x(), a.y(), ha + lift},
             reflectivity);
  }
}

}  // namespace

void add_quad(StaticMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
              const Eigen::Vector3d& d, float reflectivity) {
  const uint32_t ia = add_vertex(mesh, a), ib = add_vertex(mesh, b), ic = add_vertex(mesh, c), id = add_vertex(mesh, d);
  add_face(mesh, ia, ib, ic, reflectivity);
  add_face(mesh, ia, ic, id, reflectivity);
}

void add_box(StaticMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, float reflectivity) {
  const auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  };
  uint32_t v[8];
  for (int i = 0; i < 8; ++i) v[i] = add_vertex(mesh, corner(i));
  const int faces[5][4] = {{4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    add_face(mesh, v[f[0]], v[f[1]], v[f[2]], reflectivity);
    add_face(mesh, v[f[0]], v[f[2]], v[f[3]], reflectivity);
  }
}

void add_prism(StaticMesh& mesh, double x, double y, double z0, double z1, double radius, int sides,
               float reflectivity) {
  const uint32_t top = add_vertex(mesh, {x, y, z1});
  std::vector<uint32_t> lower, upper;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    const double px = x + radius * std::cos(a), py = y + radius * std::sin(a);
    lower.push_back(add_vertex(mesh, {px, py, z0}));
    upper.push_back(add_vertex(mesh, {px, py, z1}));
  }
  for (int k = 0; k < sides; ++k) {
    const int n = (k + 1) % sides;
    add_face(mesh, lower[k], lower[n], upper[n], reflectivity);
    add_face(mesh, lower[k], upper[n], upper[k], reflectivity);
    add_face(mesh, top, upper[k], upper[n], reflectivity);
  }
}

void add_ellipsoid(StaticMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii, float reflectivity) {
  // Icosahedron: the 12 cyclic permutations of (0, +-1, +-phi).
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Eigen::Vector3d> v = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                    {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                    {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : v) p.normalize();
  const std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::map<std::pair<int, int>, int> midpoints;
  const auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = midpoints.find(key);
    if (it != midpoints.end()) return it->second;
    v.push_back((v[a] + v[b]).normalized());
    midpoints[key] = int(v.size() - 1);
    return int(v.size() - 1);
  };
  std::vector<std::array<int, 3>> refined;
  for (const auto& f : faces) {
    const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    refined.push_back({f[0], ab, ca});
    refined.push_back({f[1], bc, ab});
    refined.push_back({f[2], ca, bc});
    refined.push_back({ab, bc, ca});
  }
  const uint32_t base = uint32_t(mesh.vertices.size());
  for (const auto& p : v) add_vertex(mesh, centre + p.cwiseProduct(radii));
  for (const auto& f : refined) add_face(mesh, base + f[0], base + f[1], base + f[2], reflectivity);
}

void add_ground_patch(StaticMesh& mesh, const HeightField& ground, double x0, double y0, double x1, double y1,
                      double lift, float reflectivity) {
  const std::vector<double> xs = ground.cuts_x(x0, x1), ys = ground.cuts_y(y0, y1);
  const uint32_t base = uint32_t(mesh.vertices.size());
  for (const double y : ys) {
    for (const double x : xs) add_vertex(mesh, {x, y, ground.height(x, y) + lift});
  }
  const uint32_t row = uint32_t(xs.size());
  for (uint32_t j = 0; j + 1 < ys.size(); ++j) {
    for (uint32_t i = 0; i + 1 < row; ++i) {
      const uint32_t a = base + j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      add_face(mesh, a, b, c, reflectivity);
      add_face(mesh, a, c, d, reflectivity);
    }
  }
}

void add_ground_skirt(StaticMesh& mesh, const HeightField& ground, double x0, double y0, double x1, double y1,
                      double lift, float reflectivity) {
  const std::vector<double> xs = ground.cuts_x(x0, x1), ys = ground.cuts_y(y0, y1);
  std::vector<Eigen::Vector2d> south, north, west, east;
  for (const double x : xs) {
    south.push_back({x, y0});
    north.push_back({x, y1});
  }
  for (const double y : ys) {
    west.push_back({x0, y});
    east.push_back({x1, y});
  }
  for (const auto* side : {&south, &north, &west, &east}) add_skirt_side(mesh, ground, *side, lift, reflectivity);
}

}  // namespace canyon::sim
