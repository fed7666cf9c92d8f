#include "tools/sim/road_path.hpp"

#include <algorithm>
#include <cmath>

namespace canyon::sim {
namespace {

Eigen::Vector2d unit(double heading) { return {std::cos(heading), std::sin(heading)}; }
Eigen::Vector2d left_normal(double heading) { return {-std::sin(heading), std::cos(heading)}; }

}  // namespace

RoadPath::RoadPath(Eigen::Vector2d start, double heading) : end_(start), end_heading_(heading) {}

void RoadPath::push(Piece piece) {
  piece.s0 = length();
  piece.start = end_;
  piece.heading = end_heading_;
  pieces_.push_back(piece);
  const double l = piece.length;
  switch (piece.kind) {
    case Kind::kLine: end_ += l * unit(end_heading_); break;
    case Kind::kArc: {
      const double h1 = end_heading_ + piece.curvature * l;
      end_ += Eigen::Vector2d(std::sin(h1) - std::sin(end_heading_), std::cos(end_heading_) - std::cos(h1)) /
              piece.curvature;
      end_heading_ = h1;
      break;
    }
    case Kind::kShift: end_ += l * unit(end_heading_) + piece.left_shift * left_normal(end_heading_); break;
  }
}

void RoadPath::add_line(double length) {
  if (length > 0) push({Kind::kLine, {}, 0, 0, length, 0, 0});
}

void RoadPath::add_arc(double radius, double angle) {
  if (angle == 0) return;
  push({Kind::kArc, {}, 0, 0, radius * std::abs(angle), (angle > 0 ? 1.0 : -1.0) / radius, 0});
}

void RoadPath::add_shift(double length, double left_shift) { push({Kind::kShift, {}, 0, 0, length, 0, left_shift}); }

const RoadPath::Piece& RoadPath::piece_at(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s, [](double v, const Piece& p) { return v < p.s0; });
  return it == pieces_.begin() ? pieces_.front() : *(it - 1);
}

PathPose RoadPath::sample(double s) const {
  if (pieces_.empty()) return {end_, end_heading_};
  s = std::clamp(s, 0.0, length());
  const Piece& p = piece_at(s);
  const double u = std::min(s - p.s0, p.length);
  switch (p.kind) {
    case Kind::kLine: return {p.start + u * unit(p.heading), p.heading};
    case Kind::kArc: {
      const double h = p.heading + p.curvature * u;
      const Eigen::Vector2d d(std::sin(h) - std::sin(p.heading), std::cos(p.heading) - std::cos(h));
      return {p.start + d / p.curvature, h};
    }
    case Kind::kShift: {
      // Lateral blend (1 - cos(pi u / L)) / 2: zero slope at both ends, so the heading is continuous.
      const double phase = M_PI * u / p.length;
      const double blend = 0.5 * (1.0 - std::cos(phase));
      const double slope = p.left_shift * 0.5 * M_PI / p.length * std::sin(phase);
      return {p.start + u * unit(p.heading) + p.left_shift * blend * left_normal(p.heading),
              p.heading + std::atan(slope)};
    }
  }
  return {end_, end_heading_};
}

}  // namespace canyon::sim
