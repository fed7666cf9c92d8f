#include "tools/sim/simulator.hpp"

#include <chrono>
#include <cmath>

#include "core/types/error.hpp"
#include "tools/sim/counter_rng.hpp"
#include "tools/sim/factors.hpp"
#include "tools/sim/handheld_motion.hpp"
#include "tools/sim/path_neighbourhood.hpp"
#include "tools/sim/scene_builder.hpp"
#include "tools/sim/traffic_setup.hpp"

namespace canyon::sim {
namespace {

constexpr double kGridExtent = 800.0;   // generated drives wander a city this far from the origin
constexpr double kDriveSampling = 5.0;  // metres between the drive's points that decide what gets built

std::vector<Eigen::Vector2d> sample_route(const Route& route) {
  std::vector<Eigen::Vector2d> points;
  const int n = int(std::ceil(route.path.length() / kDriveSampling));
  for (int k = 0; k <= n; ++k) points.push_back(route.path.sample(k * kDriveSampling).position);
  return points;
}

}  // namespace

Simulation::Simulation(const SimulationOptions& options)
    : preset_(preset_parameters(options.preset)), sensor_(sensor_by_name(options.sensor)) {
  const double period = sensor_.sweep_period_s();
  const uint64_t key = hash_key({options.seed, 0xc17e});
  frames_ = options.frames;
  stride_ = options.stride;
  if (stride_ == 0) throw InputError("the stride must be at least 1 (1 keeps every sweep)");
  std::optional<Trajectory> given;
  if (options.trajectory) {
    given = read_ego_trajectory(*options.trajectory, options.calibration, period);
    if (given->size() < 2) throw InputError(options.trajectory->string() + ": fewer than 2 poses");
    t0_ = given->stamps.front();
    // Every sweep must end within the trajectory.
    const std::size_t sweeps = std::size_t(std::floor((given->stamps.back() - t0_) / period + 1e-9));
    if (sweeps == 0) throw InputError(options.trajectory->string() + ": shorter than one sweep");
    frames_ = std::min(frames_, (sweeps - 1) / stride_ + 1);
  }
  if (frames_ == 0) throw InputError("nothing to simulate: the number of frames must be at least 1");
  // To the pose one frame after the last (the motion difference looks that far ahead).
  const double duration = double((frames_ - 1) * stride_ + stride_ + 1) * period;

  std::vector<Eigen::Vector2d> drive_points;
  std::vector<Eigen::Vector3d> given_positions;
  Agent ego;
  if (given) {
    auto interpolated = std::make_unique<InterpolatedEgo>(*given);
    const int n = int(std::ceil(duration / 0.5));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d p = interpolated->pose(t0_ + 0.5 * k).translation();
      given_positions.push_back(p);
      drive_points.push_back(p.head<2>());
    }
    const Eigen::Vector4d b = PathNeighbourhood(drive_points).bounds(kVisibleRadius + 100.0);
    grid_ = make_street_grid(preset_, b.cwiseAbs().maxCoeff(), key);
    ego_ = std::move(interpolated);
  } else {
    // A corridor is one street long enough for the whole drive.
    const double extent = preset_.corridor ? 0.5 * ego_route_length(preset_, duration) + 300.0 : kGridExtent;
    grid_ = make_street_grid(preset_, extent, key);
    ego = ego_agent(preset_, grid_, duration, hash_key({key, 0xe90}));
    drive_points = sample_route(ego.route);
  }
  const PathNeighbourhood drive(drive_points);

  CityRequest city;
  city.preset = &preset_;
  city.grid = &grid_;
  city.drive = &drive;
  city.keep_clear = given ? &drive : nullptr;
  city.key = hash_key({key, 0xc1731});
  const Eigen::Vector4d bounds = drive.bounds(kVisibleRadius + 50.0);
  city.ground = given ? ground_under(given_positions, kSensorMountHeight, bounds)
                      : preset_ground(preset_, bounds, hash_key({key, 0x960d}));
  scene_ = build_city(city);

  TrafficRequest request;
  request.preset = &preset_;
  request.grid = &grid_;
  request.drive = &drive;
  request.duration = duration;
  request.keep_free = drive_points.front();
  request.key = hash_key({key, 0x7aff1c});
  std::vector<Agent> agents = populate_traffic(request);
  if (!given) agents.insert(agents.begin(), std::move(ego));
  traffic_ =
      std::make_unique<Traffic>(std::move(agents), grid_, scene_.ground, t0_ - kTrafficWarmUp, t0_ + duration + 1.0);
  if (!given) ego_ = std::make_unique<AgentEgo>(*traffic_, 0);
  if (options.handheld) ego_ = std::make_unique<HandheldEgo>(std::move(ego_), hash_key({options.seed, 0x4a4d}));

  caster_ = std::make_unique<RayCaster>(scene_);
  sweep_ = std::make_unique<SweepSimulator>(sensor_, *caster_, *ego_, traffic_.get(), hash_key({options.seed, 0x5ee9}),
                                            options.distortion);
}

Frame Simulation::simulate_frame(std::size_t frame, const std::function<void()>& alongside) {
  Frame f;
  const double t = stamp(frame);
  f.cloud = sweep_->simulate(frame, t, alongside);
  f.record.stamp = t;
  f.record.pose = ego_->pose(t);
  f.record.motion_difference =
      motion_difference(f.record.pose, ego_->pose(t + double(stride_) * sensor_.sweep_period_s()));
  f.record.moving_share = moving_share(f.cloud);
  f.record.mask_elevation_deg = mask_elevation_deg(scene_.buildings, f.record.pose.translation());
  return f;
}

void run_simulation(const SimulationOptions& options, const std::function<void(const SimulationProgress&)>& progress) {
  Simulation simulation(options);
  const SequenceWriter writer(options.output);
  std::vector<FrameRecord> records;
  if (progress) progress({0, simulation.frames(), 0.0});
  const auto start = std::chrono::steady_clock::now();
  const auto written = [&](std::size_t frames_done) {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (progress) progress({frames_done, simulation.frames(), elapsed.count()});
  };
  // Each scan is compressed and written by one of the threads casting the next sweep.
  PointCloud previous;
  for (std::size_t k = 0; k < simulation.frames(); ++k) {
    Frame frame = simulation.simulate_frame(k, [&] {
      if (k > 0) writer.write_scan(k - 1, previous);
    });
    records.push_back(frame.record);
    if (k > 0) written(k);
    previous = std::move(frame.cloud);
  }
  writer.write_scan(simulation.frames() - 1, previous);
  written(simulation.frames());
  writer.write_side_files(records);
}

}  // namespace canyon::sim
