// The simulated HDL-32E against real data: the decoded frames of a real capture
// ($CANYON_DATA/velodyne_reference/hdl32_example) for rings, azimuth direction and firing times, and the
// real scans of $CANYON_DATA/fast_gicp_pair for the number of points per sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include "core/io/scan_io.hpp"
#include "tests/sim/sim_test_support.hpp"
#include "tests/support/test_data.hpp"
#include "tools/sim/ray_caster.hpp"
#include "tools/sim/simulator.hpp"
#include "tools/sim/sweep.hpp"

namespace canyon::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// One point of a frame_XX.bin (see the folder's PROVENANCE.md): 28 packed little-endian bytes.
struct DecodedPoint {
  float x, y, z, intensity;
  uint32_t time_ns;
  uint16_t azimuth_cdeg, ring, packet;
  uint8_t block, channel;
};

std::vector<DecodedPoint> read_decoded_frame(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<DecodedPoint> points(bytes.size() / 28);
  for (std::size_t n = 0; n < points.size(); ++n) {
    const char* b = bytes.data() + 28 * n;
    DecodedPoint& p = points[n];
    std::memcpy(&p.x, b, 16);
    std::memcpy(&p.time_ns, b + 16, 4);
    std::memcpy(&p.azimuth_cdeg, b + 20, 2);
    std::memcpy(&p.ring, b + 22, 2);
    std::memcpy(&p.packet, b + 24, 2);
    p.block = uint8_t(b[26]);
    p.channel = uint8_t(b[27]);
  }
  return points;
}

const char* const kDecoded = "velodyne_reference/hdl32_example/frame_00.bin";

TEST(VelodyneReference, RingsMatchTheRealDecode) {
  CANYON_REQUIRE_DATA(kDecoded);
  const auto decoded = read_decoded_frame(canyon::test::data_dir() / kDecoded);
  ASSERT_GT(decoded.size(), 40000u);
  const SensorModel sensor = hdl32e();
  // The decode's channel is the firing-order laser id; its ring the elevation rank.
  std::map<int, int> ring_of_channel;
  std::vector<double> worst(32, 0.0);
  for (const DecodedPoint& p : decoded) {
    ring_of_channel[p.channel] = p.ring;
    const double elevation = std::atan2(double(p.z), std::hypot(double(p.x), double(p.y))) * kDeg;
    worst[p.ring] = std::max(worst[p.ring], std::abs(elevation - sensor.lasers[p.channel].elevation_deg));
  }
  ASSERT_EQ(ring_of_channel.size(), 32u);
  for (const auto& [channel, ring] : ring_of_channel) {
    EXPECT_EQ(sensor.lasers[channel].ring, ring) << "laser " << channel;
    EXPECT_LT(worst[ring], 0.01) << "ring " << ring << ": elevation of the real points vs the model";
  }
}

TEST(VelodyneReference, AzimuthTurnsClockwiseFromForwardAsInTheRealDecode) {
  CANYON_REQUIRE_DATA(kDecoded);
  const auto decoded = read_decoded_frame(canyon::test::data_dir() / kDecoded);
  // Real: the frame starts as the azimuth wraps through 0 (forward), and the angle of the points in the
  // x-y plane falls with time (clockwise seen from above).
  EXPECT_LT(decoded.front().azimuth_cdeg, 100);
  const auto angle = [](float x, float y) { return std::atan2(double(y), double(x)) * kDeg; };
  int real_clockwise = 0, real_steps = 0;
  for (std::size_t n = 1000; n + 1000 < decoded.size(); n += 997) {
    const DecodedPoint& a = decoded[n];
    const DecodedPoint& b = decoded[n + 200];
    real_clockwise += std::remainder(angle(b.x, b.y) - angle(a.x, a.y), 360.0) < 0 ? 1 : 0;
    ++real_steps;
  }
  EXPECT_EQ(real_clockwise, real_steps);

  const StaticScene room = test::room_scene(20.0);
  const RayCaster caster(room);
  const test::ConstantVelocityEgo still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(),
                                        Eigen::Vector3d::Zero());
  const SensorModel sensor = hdl32e();
  SweepSimulator sweep(sensor, caster, still, nullptr, 1, true);
  const PointCloud cloud = sweep.simulate(0, 0.0);
  EXPECT_LT(std::abs(angle(cloud.points.front().x, cloud.points.front().y)), 0.1) << "starts facing forward";
  int sim_clockwise = 0, sim_steps = 0;
  for (std::size_t n = 1000; n + 1000 < cloud.size(); n += 997) {
    const double step = std::remainder(
        angle(cloud.points[n + 200].x, cloud.points[n + 200].y) - angle(cloud.points[n].x, cloud.points[n].y), 360.0);
    sim_clockwise += step < 0 ? 1 : 0;
    ++sim_steps;
  }
  EXPECT_EQ(sim_clockwise, sim_steps);
}

TEST(VelodyneReference, FiringTimesMatchTheRealDecode) {
  CANYON_REQUIRE_DATA(kDecoded);
  const auto decoded = read_decoded_frame(canyon::test::data_dir() / kDecoded);
  const SensorModel sensor = hdl32e();
  // Within a block: each channel's time after the block's first firing. The reference decoder divides
  // where the driver's table rounds (lasers in pairs), a slip of at most 0.576 us (PROVENANCE.md).
  // Blocks whose first laser returned give each block's start time.
  std::map<std::pair<int, int>, uint32_t> block_start;
  for (const DecodedPoint& p : decoded) {
    if (p.channel == 0) block_start[{p.packet, p.block}] = p.time_ns;
  }
  double worst_slip = 0.0;
  std::size_t compared = 0;
  for (const DecodedPoint& p : decoded) {
    const auto start = block_start.find({p.packet, p.block});
    if (start == block_start.end()) continue;
    const double real = (double(p.time_ns) - double(start->second)) * 1e-9;
    const double model = sensor.lasers[p.channel].firing_offset_s - sensor.lasers[0].firing_offset_s;
    worst_slip = std::max(worst_slip, std::abs(real - model));
    ++compared;
  }
  std::printf("%zu real firings: largest difference from the model's firing offset %.3f us\n", compared,
              worst_slip * 1e6);
  EXPECT_GT(compared, 30000u);
  EXPECT_LE(worst_slip, 0.6e-6) << "seconds";
  // Between blocks of one packet: one firing sequence, 46.08 us.
  std::vector<double> gaps;
  for (auto it = block_start.begin(); std::next(it) != block_start.end(); ++it) {
    const auto next = std::next(it);
    if (next->first.first == it->first.first) gaps.push_back((next->second - it->second) * 1e-9);
  }
  ASSERT_FALSE(gaps.empty());
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  EXPECT_NEAR(gaps[gaps.size() / 2], sensor.sequence_period_s, 1e-8);
}

TEST(VelodyneReference, PointsPerSweepAreThoseOfRealScans) {
  CANYON_REQUIRE_DATA("fast_gicp_pair/251370668.pcd");
  double real_mean = 0.0;
  for (const char* name : {"251370668.pcd", "251371071.pcd"}) {
    ScanReadReport report;
    const PointCloud real = read_scan(canyon::test::data_dir() / "fast_gicp_pair" / name, &report);
    std::printf("real HDL-32E %s: %zu points (%zu NaN and %zu zero points excluded)\n", name, real.size(),
                report.dropped_nonfinite, report.dropped_zero);
    real_mean += 0.5 * double(real.size());
  }
  for (const Preset preset : {Preset::kCanyon, Preset::kViaduct, Preset::kOpen, Preset::kCorridor}) {
    SimulationOptions options;
    options.preset = preset;
    options.frames = 1;
    options.seed = 3;
    Simulation simulation(options);
    const std::size_t points = simulation.simulate_frame(0).cloud.size();
    std::printf("simulated HDL-32E, %s preset: %zu points per sweep (real mean %.0f)\n", preset_name(preset).c_str(),
                points, real_mean);
    EXPECT_NEAR(double(points), real_mean, 0.2 * real_mean) << preset_name(preset);
  }
}

}  // namespace
}  // namespace canyon::sim
