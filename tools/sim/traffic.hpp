#pragma once
// Everything that moves along a route: the ego vehicle, cars, buses, trucks and pedestrians. Vehicles
// drive by the Intelligent Driver Model (Treiber et al. 2000): they keep to their cruise speed, slow for
// turns, follow the vehicle ahead at a safe headway and stop at red lights. The whole crowd is simulated
// once, in fixed steps and a fixed order; afterwards any agent's pose at any time is a lookup.
#include <Eigen/Geometry>
#include <vector>

#include "tools/sim/city_layout.hpp"
#include "tools/sim/height_field.hpp"
#include "tools/sim/route_planner.hpp"
#include "tools/sim/scene.hpp"

namespace canyon::sim {

struct Agent {
  Route route;
  BodyShape body;
  double level = 0.0;  // height of its road above the ground (viaduct decks)
  double cruise_speed = 10.0;
  double initial_s = 0.0;
  bool drives = true;  // false: walks at cruise speed, ignoring lights and others
  bool ego = false;    // the sensor's vehicle: never ray-cast
};

// s(t) in fixed steps of constant acceleration, so s and v between steps are exact.
struct MotionTable {
  double t0 = 0.0, dt = 0.1;
  std::vector<double> s, v, a;  // at the start of each step

  double s_at(double t) const;
  double v_at(double t) const;
};

class Traffic {
 public:
  // Simulates every agent from t_begin to t_end (seconds); lights are read from `grid`.
  Traffic(std::vector<Agent> agents, const StreetGrid& grid, const HeightField& ground, double t_begin, double t_end);

  std::size_t size() const { return agents_.size(); }
  const Agent& agent(std::size_t k) const { return agents_[k]; }
  const MotionTable& motion(std::size_t k) const { return motions_[k]; }
  // The body frame at time t: origin on the road under the body's centre, x forward, z along the road's
  // normal (so vehicles pitch and roll with the grades).
  Eigen::Isometry3d pose(std::size_t k, double t) const;

 private:
  void simulate(const StreetGrid& grid, double t_begin, double t_end);

  std::vector<Agent> agents_;
  std::vector<MotionTable> motions_;
  HeightField ground_;
};

// The frame of something standing on the ground at `position` facing `heading`, `lift` above the road.
Eigen::Isometry3d ground_frame(const HeightField& ground, const Eigen::Vector2d& position, double heading, double lift);

}  // namespace canyon::sim
