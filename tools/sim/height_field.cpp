#include "tools/sim/height_field.hpp"

#include <algorithm>
#include <cmath>

namespace canyon::sim {

HeightField::HeightField(Eigen::Vector2d origin, double cell, int nx, int ny,
                         const std::function<double(double, double)>& height_of)
    : origin_(origin), cell_(cell), nx_(nx), ny_(ny), heights_(std::size_t(nx) * std::size_t(ny)) {
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      heights_[std::size_t(j) * nx + i] = height_of(origin.x() + i * cell, origin.y() + j * cell);
    }
  }
}

HeightField HeightField::flat() { return HeightField(); }

double HeightField::node(int i, int j) const { return heights_[std::size_t(j) * nx_ + i]; }

void HeightField::locate(double x, double y, int& i, int& j, double& fx, double& fy) const {
  const double gx = std::clamp((x - origin_.x()) / cell_, 0.0, double(nx_ - 1));
  const double gy = std::clamp((y - origin_.y()) / cell_, 0.0, double(ny_ - 1));
  i = std::min(int(gx), nx_ - 2);
  j = std::min(int(gy), ny_ - 2);
  fx = gx - i;
  fy = gy - j;
}

double HeightField::height(double x, double y) const {
  if (heights_.empty()) return 0.0;
  int i, j;
  double fx, fy;
  locate(x, y, i, j, fx, fy);
  const double h00 = node(i, j), h10 = node(i + 1, j), h01 = node(i, j + 1), h11 = node(i + 1, j + 1);
  return (1 - fy) * ((1 - fx) * h00 + fx * h10) + fy * ((1 - fx) * h01 + fx * h11);
}

Eigen::Vector2d HeightField::gradient(double x, double y) const {
  if (heights_.empty()) return Eigen::Vector2d::Zero();
  int i, j;
  double fx, fy;
  locate(x, y, i, j, fx, fy);
  const double h00 = node(i, j), h10 = node(i + 1, j), h01 = node(i, j + 1), h11 = node(i + 1, j + 1);
  const double dx = ((1 - fy) * (h10 - h00) + fy * (h11 - h01)) / cell_;
  const double dy = ((1 - fx) * (h01 - h00) + fx * (h11 - h10)) / cell_;
  return {dx, dy};
}

double HeightField::lowest_under(double x0, double y0, double x1, double y1) const {
  return std::min(
      {height(x0, y0), height(x1, y0), height(x0, y1), height(x1, y1), height(0.5 * (x0 + x1), 0.5 * (y0 + y1))});
}

std::vector<double> HeightField::cuts(double a, double b, double origin) const {
  std::vector<double> out{a};
  if (!heights_.empty()) {
    for (double k = std::floor((a - origin) / cell_) + 1; origin + k * cell_ < b; ++k) {
      if (origin + k * cell_ > a) out.push_back(origin + k * cell_);
    }
  }
  out.push_back(b);
  return out;
}

std::vector<double> HeightField::cuts_x(double x0, double x1) const { return cuts(x0, x1, origin_.x()); }
std::vector<double> HeightField::cuts_y(double y0, double y1) const { return cuts(y0, y1, origin_.y()); }

}  // namespace canyon::sim
