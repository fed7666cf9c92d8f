#pragma once
// The ground's height as a regular grid, interpolated bilinearly. Everything that stands on the ground
// (road mesh, kerbs, buildings, vehicles, the ego sensor) reads this one surface, so they agree.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace canyon::sim {

class HeightField {
 public:
  HeightField() = default;
  // A grid of nx x ny nodes, `cell` metres apart, node (0, 0) at `origin`, heights from `height_of`.
  HeightField(Eigen::Vector2d origin, double cell, int nx, int ny,
              const std::function<double(double, double)>& height_of);

  // Flat ground at z = 0 everywhere (the grid is never consulted).
  static HeightField flat();

  double height(double x, double y) const;
  // d height / dx and d height / dy of the bilinear patch under (x, y).
  Eigen::Vector2d gradient(double x, double y) const;
  // The lowest height at the four corners and centre of an axis-aligned rectangle: a footing that
  // keeps boxes on sloped ground from floating.
  double lowest_under(double x0, double y0, double x1, double y1) const;

  // x0, the grid lines strictly between, and x1: where a surface over [x0, x1] must bend to follow the
  // field exactly at the grid nodes.
  std::vector<double> cuts_x(double x0, double x1) const;
  std::vector<double> cuts_y(double y0, double y1) const;

 private:
  double node(int i, int j) const;
  // Cell index and fractions of (x, y), clamped to the grid.
  void locate(double x, double y, int& i, int& j, double& fx, double& fy) const;
  std::vector<double> cuts(double a, double b, double origin) const;

  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<double> heights_;
};

}  // namespace canyon::sim
