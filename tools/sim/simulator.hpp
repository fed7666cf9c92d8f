#pragma once
// A whole simulated drive: the world (city, traffic, ego motion, sensor) built once from the options,
// then one sweep per frame, written as a sequence.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "tools/sim/city_layout.hpp"
#include "tools/sim/ego_trajectory.hpp"
#include "tools/sim/preset.hpp"
#include "tools/sim/ray_caster.hpp"
#include "tools/sim/scene.hpp"
#include "tools/sim/sensor_model.hpp"
#include "tools/sim/sequence_writer.hpp"
#include "tools/sim/sweep.hpp"
#include "tools/sim/traffic.hpp"

namespace canyon::sim {

struct SimulationOptions {
  Preset preset = Preset::kCanyon;
  std::size_t frames = 100;
  uint64_t seed = 1;
  std::string sensor = "hdl32e";
  std::optional<std::filesystem::path> trajectory;   // drive along this KITTI/TUM file instead
  std::optional<std::filesystem::path> calibration;  // KITTI calib Tr for a camera-frame trajectory
  bool distortion = true;
  std::size_t stride = 1;  // keep every stride-th sweep (10 Hz / 5 = 2 Hz keyframes); the sensor turns on
  bool handheld = false;   // shake the sensor as a hand would (handheld_motion.hpp)
  std::filesystem::path output;
};

struct Frame {
  PointCloud cloud;
  FrameRecord record;
};

class Simulation {
 public:
  explicit Simulation(const SimulationOptions& options);

  std::size_t frames() const { return frames_; }
  double stamp(std::size_t frame) const { return t0_ + double(frame * stride_) * sensor_.sweep_period_s(); }
  // `alongside` runs on one of the casting threads (see SweepSimulator::simulate).
  Frame simulate_frame(std::size_t frame, const std::function<void()>& alongside = {});

  const SensorModel& sensor() const { return sensor_; }
  const StaticScene& scene() const { return scene_; }
  const Traffic& traffic() const { return *traffic_; }
  const EgoTrajectory& ego() const { return *ego_; }
  const RayCaster& caster() const { return *caster_; }

 private:
  PresetParameters preset_;
  SensorModel sensor_;
  std::size_t frames_ = 0;
  std::size_t stride_ = 1;
  double t0_ = 0.0;
  StreetGrid grid_;
  StaticScene scene_;
  std::unique_ptr<Traffic> traffic_;
  std::unique_ptr<EgoTrajectory> ego_;
  std::unique_ptr<RayCaster> caster_;
  std::unique_ptr<SweepSimulator> sweep_;
};

struct SimulationProgress {
  std::size_t frames_done = 0;
  std::size_t frames_total = 0;
  double elapsed_s = 0.0;  // since the first frame started
};

// Builds the world, simulates every frame and writes the sequence to options.output. `progress` is
// called once the world is built (0 frames done) and after each scan is written.
void run_simulation(const SimulationOptions& options,
                    const std::function<void(const SimulationProgress&)>& progress = {});

}  // namespace canyon::sim
