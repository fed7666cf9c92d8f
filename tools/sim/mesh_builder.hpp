#pragma once
// Appends simple solids to a triangle mesh: boxes, vertical prisms (trunks, poles, pillars), ellipsoids
// (tree crowns) and patches that follow the ground (road, sidewalk slabs, their kerbs).
#include <Eigen/Core>

#include "tools/sim/height_field.hpp"
#include "tools/sim/scene.hpp"

namespace canyon::sim {

void add_quad(StaticMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
              const Eigen::Vector3d& d, float reflectivity);

// An axis-aligned box without its bottom face (it stands on something).
void add_box(StaticMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, float reflectivity);
// A vertical prism of `sides` faces around (x, y) from z0 to z1, closed on top.
void add_prism(StaticMesh& mesh, double x, double y, double z0, double z1, double radius, int sides,
               float reflectivity);
// An ellipsoid as a once-subdivided icosahedron (80 faces).
void add_ellipsoid(StaticMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& radii, float reflectivity);

// The ground over [x0, x1] x [y0, y1] raised by `lift`, triangulated on the height field's grid lines so it
// follows the grades.
void add_ground_patch(StaticMesh& mesh, const HeightField& ground, double x0, double y0, double x1, double y1,
                      double lift, float reflectivity);
// The four vertical faces between the ground and `lift` above it around [x0, x1] x [y0, y1]: kerbs.
void add_ground_skirt(StaticMesh& mesh, const HeightField& ground, double x0, double y0, double x1, double y1,
                      double lift, float reflectivity);

}  // namespace canyon::sim
