#include "tools/sim/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace canyon::sim {
namespace {

// IDM parameters for urban traffic (Treiber & Kesting, "Traffic Flow Dynamics", table 11.2).
constexpr double kComfortableBraking = 2.0;  // m/s^2
constexpr double kHardestBraking = 8.0;
constexpr double kStopBraking = 4.0;  // beyond this a driver runs the amber
constexpr double kHeadway = 1.4;      // s
constexpr double kStandstillGap = 2.0;
constexpr double kLookAhead = 60.0;     // m: farthest leader considered
constexpr double kLaneHalfWidth = 1.6;  // a leader's centre is this close to our line
constexpr double kCell = 20.0;          // spatial hash cell
constexpr double kStep = 0.1;           // s; the IDM is stable far beyond this

double max_acceleration(const Agent& agent) { return agent.body.label == PointLabel::kCar || agent.ego ? 1.4 : 1.0; }

struct Obstacle {
  double gap;
  double speed;
};

struct Kinematics {
  Eigen::Vector2d position;
  Eigen::Vector2d direction;
};

int64_t cell_index(double coordinate) { return int64_t(std::floor(coordinate / kCell)); }
int64_t cell_key(int64_t cx, int64_t cy) { return cx * 1000003 + cy; }

double zone_factor(const Route& route, double s) {
  auto it = std::upper_bound(route.zone_starts.begin(), route.zone_starts.end(), s);
  if (it == route.zone_starts.begin()) return route.zone_factors.empty() ? 1.0 : route.zone_factors.front();
  return route.zone_factors[std::size_t(it - route.zone_starts.begin()) - 1];
}

// The speed a driver aims for at s: cruise, capped by turns here and braking room to turns ahead.
double desired_speed(const Agent& agent, double s) {
  double v0 = agent.cruise_speed * zone_factor(agent.route, s);
  for (const SpeedLimit& limit : agent.route.limits) {
    if (limit.s_end < s) continue;
    if (limit.s_begin > s + kLookAhead) break;
    const double room = std::max(0.0, limit.s_begin - s);
    v0 = std::min(v0, std::sqrt(limit.speed * limit.speed + 2.0 * kComfortableBraking * room));
  }
  return std::max(v0, 0.5);
}

double idm_acceleration(double v, double v0, double a_max, const Obstacle& nearest) {
  if (nearest.gap <= 0.1) return -kHardestBraking;
  const double dv = v - nearest.speed;
  const double wanted =
      kStandstillGap + std::max(0.0, v * kHeadway + v * dv / (2.0 * std::sqrt(a_max * kComfortableBraking)));
  const double a = a_max * (1.0 - std::pow(v / v0, 4) - (wanted / nearest.gap) * (wanted / nearest.gap));
  return std::clamp(a, -kHardestBraking, a_max);
}

}  // namespace

double MotionTable::s_at(double t) const {
  const int n = int(s.size());
  const int k = std::clamp(int(std::floor((t - t0) / dt)), 0, n - 1);
  const double tau = std::clamp(t - (t0 + k * dt), 0.0, dt);
  return s[k] + v[k] * tau + 0.5 * a[k] * tau * tau;
}

double MotionTable::v_at(double t) const {
  const int n = int(s.size());
  const int k = std::clamp(int(std::floor((t - t0) / dt)), 0, n - 1);
  const double tau = std::clamp(t - (t0 + k * dt), 0.0, dt);
  return v[k] + a[k] * tau;
}

Eigen::Isometry3d ground_frame(const HeightField& ground, const Eigen::Vector2d& position, double heading,
                               double lift) {
  const Eigen::Vector2d g = ground.gradient(position.x(), position.y());
  const double c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector3d forward(c, s, g.x() * c + g.y() * s);
  const Eigen::Vector3d left(-s, c, -g.x() * s + g.y() * c);
  const Eigen::Vector3d x = forward.normalized();
  const Eigen::Vector3d z = x.cross(left).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = Eigen::Vector3d(position.x(), position.y(), ground.height(position.x(), position.y()) + lift);
  return T;
}

Traffic::Traffic(std::vector<Agent> agents, const StreetGrid& grid, const HeightField& ground, double t_begin,
                 double t_end)
    : agents_(std::move(agents)), ground_(ground) {
  simulate(grid, t_begin, t_end);
}

void Traffic::simulate(const StreetGrid& grid, double t_begin, double t_end) {
  const std::size_t n = agents_.size();
  const int steps = int(std::ceil((t_end - t_begin) / kStep)) + 2;
  motions_.assign(n, MotionTable{t_begin, kStep, {}, {}, {}});
  std::vector<double> s(n), v(n), a(n);
  std::vector<std::size_t> next_stop(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    s[k] = agents_[k].initial_s;
    v[k] = agents_[k].drives ? desired_speed(agents_[k], s[k]) : agents_[k].cruise_speed;
    motions_[k].s.reserve(steps);
    motions_[k].v.reserve(steps);
    motions_[k].a.reserve(steps);
  }
  std::vector<Kinematics> kin(n);
  std::vector<std::pair<int64_t, std::size_t>> cells;
  for (int step = 0; step < steps; ++step) {
    const double t = t_begin + step * kStep;
    cells.clear();
    for (std::size_t k = 0; k < n; ++k) {
      if (!agents_[k].drives) continue;
      const PathPose p = agents_[k].route.path.sample(s[k]);
      kin[k] = {p.position, {std::cos(p.heading), std::sin(p.heading)}};
      cells.push_back({cell_key(cell_index(p.position.x()), cell_index(p.position.y())), k});
    }
    std::sort(cells.begin(), cells.end());

    for (std::size_t k = 0; k < n; ++k) {
      const Agent& agent = agents_[k];
      if (!agent.drives) {
        a[k] = 0.0;
        continue;
      }
      const double half_length = 0.5 * agent.body.length;
      const Route& route = agent.route;
      Obstacle nearest{route.path.length() - s[k] - half_length, 0.0};  // the route's end
      const auto consider = [&](double gap, double speed) {
        if (gap < nearest.gap) nearest = {gap, speed};
      };
      // The vehicle ahead: same level, nearly the same heading, within half a lane of our line.
      const Kinematics& me = kin[k];
      // Only the cells under the strip ahead of us can hold a leader.
      const Eigen::Vector2d ahead = me.position + kLookAhead * me.direction;
      const Eigen::Vector2d lo = me.position.cwiseMin(ahead).array() - kLaneHalfWidth;
      const Eigen::Vector2d hi = me.position.cwiseMax(ahead).array() + kLaneHalfWidth;
      for (int64_t cx = cell_index(lo.x()); cx <= cell_index(hi.x()); ++cx) {
        for (int64_t cy = cell_index(lo.y()); cy <= cell_index(hi.y()); ++cy) {
          const int64_t key = cell_key(cx, cy);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(key, std::size_t(0)));
          for (; it != cells.end() && it->first == key; ++it) {
            const std::size_t o = it->second;
            if (o == k || std::abs(agents_[o].level - agent.level) > 1.0) continue;
            if (kin[o].direction.dot(me.direction) < 0.82) continue;  // within 35 degrees
            const Eigen::Vector2d rel = kin[o].position - me.position;
            const double along = rel.dot(me.direction);
            const double lateral = me.direction.x() * rel.y() - me.direction.y() * rel.x();
            if (along <= 0.0 || along > kLookAhead || std::abs(lateral) > kLaneHalfWidth) continue;
            consider(along - half_length - 0.5 * agents_[o].body.length, v[o]);
          }
        }
      }
      // A red light ahead that we can still stop for.
      while (next_stop[k] < route.stops.size() && route.stops[next_stop[k]].s < s[k] + half_length - 0.5)
        ++next_stop[k];
      if (next_stop[k] < route.stops.size()) {
        const StopLine& stop = route.stops[next_stop[k]];
        const double gap = stop.s - s[k] - half_length;
        if (gap < 100.0 && !grid.green(stop.i, stop.j, stop.axis, t) &&
            v[k] * v[k] <= 2.0 * kStopBraking * std::max(gap, 0.01)) {
          consider(gap, 0.0);
        }
      }
      a[k] = idm_acceleration(v[k], desired_speed(agent, s[k]), max_acceleration(agent), nearest);
    }

    for (std::size_t k = 0; k < n; ++k) {
      if (v[k] + a[k] * kStep < 0.0) a[k] = -v[k] / kStep;  // come to rest exactly at the step's end
      motions_[k].s.push_back(s[k]);
      motions_[k].v.push_back(v[k]);
      motions_[k].a.push_back(a[k]);
      s[k] += v[k] * kStep + 0.5 * a[k] * kStep * kStep;
      v[k] += a[k] * kStep;
    }
  }
}

Eigen::Isometry3d Traffic::pose(std::size_t k, double t) const {
  const Agent& agent = agents_[k];
  const PathPose p = agent.route.path.sample(motions_[k].s_at(t));
  return ground_frame(ground_, p.position, p.heading, agent.level);
}

}  // namespace canyon::sim
