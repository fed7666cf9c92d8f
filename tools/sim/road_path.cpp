#include "tools/sim/road_path.hpp"

#include <algorithm>
#include <cmath>

namespace canyon::sim {
namespace {

constexpr int kTurnSteps = 64;  // Simpson steps of a turn's position: errors far below a micrometre

Eigen::Vector2d unit(double heading) { return {std::cos(heading), std::sin(heading)}; }
Eigen::Vector2d left_normal(double heading) { return {-std::sin(heading), std::cos(heading)}; }

// A smooth step from 0 to 1 over x in [0, 1] whose first two derivatives vanish at both ends.
double smooth_step(double x) { return x - std::sin(2.0 * M_PI * x) / (2.0 * M_PI); }
double smooth_step_slope(double x) { return 1.0 - std::cos(2.0 * M_PI * x); }

// Heading u along a turn of `angle` over `length`: the curvature angle * 2 sin^2(pi u / length) / length.
double turn_heading(double start_heading, double angle, double length, double u) {
  return start_heading + angle * smooth_step(u / length);
}

// The displacement from u0 to u1 along a turn, by Simpson's rule on its heading.
Eigen::Vector2d turn_step(double start_heading, double angle, double length, double u0, double u1) {
  const auto h = [&](double u) { return turn_heading(start_heading, angle, length, u); };
  return (u1 - u0) / 6.0 * (unit(h(u0)) + 4.0 * unit(h(0.5 * (u0 + u1))) + unit(h(u1)));
}

}  // namespace

RoadPath::RoadPath(Eigen::Vector2d start, double heading) : end_(start), end_heading_(heading) {}

void RoadPath::push(Piece piece) {
  piece.s0 = length();
  piece.start = end_;
  piece.heading = end_heading_;
  const double l = piece.length;
  switch (piece.kind) {
    case Kind::kLine:
      end_ += l * unit(end_heading_);
      break;
    case Kind::kTurn: {
      piece.nodes.push_back(piece.start);
      for (int k = 0; k < kTurnSteps; ++k) {
        const double u0 = l * k / kTurnSteps, u1 = l * (k + 1) / kTurnSteps;
        piece.nodes.push_back(piece.nodes.back() + turn_step(piece.heading, piece.amount, l, u0, u1));
      }
      end_ = piece.nodes.back();
      end_heading_ += piece.amount;
      break;
    }
    case Kind::kShift:
      end_ += l * unit(end_heading_) + piece.amount * left_normal(end_heading_);
      break;
  }
  pieces_.push_back(std::move(piece));
}

void RoadPath::add_line(double length) {
  if (length > 0) push({Kind::kLine, {}, 0, 0, length, 0, {}});
}

void RoadPath::add_turn(double corner_distance, double angle) {
  if (angle == 0) return;
  // Where the tangent lines of a unit-length turn meet, along its start direction.
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  for (int k = 0; k < kTurnSteps; ++k)
    end += turn_step(0.0, angle, 1.0, double(k) / kTurnSteps, double(k + 1) / kTurnSteps);
  const double reach = end.x() - end.y() / std::tan(angle);
  push({Kind::kTurn, {}, 0, 0, corner_distance / reach, angle, {}});
}

void RoadPath::add_shift(double length, double left_shift) { push({Kind::kShift, {}, 0, 0, length, left_shift, {}}); }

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
    case Kind::kLine:
      return {p.start + u * unit(p.heading), p.heading};
    case Kind::kTurn: {
      const int k = std::min(int(u / p.length * kTurnSteps), kTurnSteps - 1);
      const double u0 = p.length * k / kTurnSteps;
      return {p.nodes[k] + turn_step(p.heading, p.amount, p.length, u0, u),
              turn_heading(p.heading, p.amount, p.length, u)};
    }
    case Kind::kShift: {
      const double x = u / p.length;
      return {p.start + u * unit(p.heading) + p.amount * smooth_step(x) * left_normal(p.heading),
              p.heading + std::atan(p.amount / p.length * smooth_step_slope(x))};
    }
  }
  return {end_, end_heading_};
}

}  // namespace canyon::sim
