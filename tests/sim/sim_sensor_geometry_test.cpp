// Sensor geometry against the data sheets: ring elevations, the firing schedule of every laser, and the
// rotation, for the three sensors. A closed room makes every beam return, so point n is laser n % L of
// firing sequence n / L.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/sim/sim_test_support.hpp"
#include "tools/sim/ray_caster.hpp"
#include "tools/sim/sweep.hpp"

namespace canyon::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Data-sheet elevations by ring (0 = lowest), written out here independently of sensor_model.cpp.
std::vector<double> datasheet_elevations(const std::string& sensor) {
  if (sensor == "hdl32e") {
    return {-30.67, -29.33, -28.00, -26.67, -25.33, -24.00, -22.67, -21.33, -20.00, -18.67, -17.33,
            -16.00, -14.67, -13.33, -12.00, -10.67, -9.33,  -8.00,  -6.67,  -5.33,  -4.00,  -2.67,
            -1.33,  0.00,   1.33,   2.67,   4.00,   5.33,   6.67,   8.00,   9.33,   10.67};
  }
  std::vector<double> e;
  if (sensor == "vlp16") {
    for (int r = 0; r < 16; ++r) e.push_back(-15.0 + 2.0 * r);
  } else {
    for (int r = 0; r < 64; ++r) e.push_back(-24.8 + r * 26.8 / 63.0);  // +2 .. -24.8 in 64 equal steps
  }
  return e;
}

// Manual firing times: sequence q, laser l (firing order), seconds from the sweep start.
double manual_firing_time(const std::string& sensor, int q, int l) {
  if (sensor == "hdl32e") return (46.08 * q + 1.152 * (l / 2)) * 1e-6;  // lasers fire in pairs
  if (sensor == "vlp16") return (55.296 * q + 2.304 * l) * 1e-6;
  return (48.0 * q + 1.5 * (l / 2)) * 1e-6;  // upper and lower block fire together
}

struct RoomSweep {
  SensorModel sensor;
  PointCloud cloud;
};

RoomSweep sweep_in_room(const std::string& name) {
  const StaticScene room = test::room_scene(20.0);
  const RayCaster caster(room);
  const test::ConstantVelocityEgo still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(),
                                        Eigen::Vector3d::Zero());
  RoomSweep out{sensor_by_name(name), {}};
  SweepSimulator sweep(out.sensor, caster, still, nullptr, 7, true);
  out.cloud = sweep.simulate(0, 0.0);
  return out;
}

class SensorGeometry : public ::testing::TestWithParam<std::string> {};

TEST_P(SensorGeometry, RingElevationsMatchTheDataSheet) {
  const RoomSweep s = sweep_in_room(GetParam());
  const std::vector<double> expected = datasheet_elevations(GetParam());
  ASSERT_EQ(s.sensor.ring_count(), expected.size());
  std::vector<double> worst(expected.size(), 0.0);
  std::vector<std::size_t> count(expected.size(), 0);
  for (std::size_t n = 0; n < s.cloud.size(); ++n) {
    const Vec3f& p = s.cloud.points[n];
    const double elevation = std::atan2(double(p.z), std::hypot(double(p.x), double(p.y))) * kDeg;
    const uint16_t ring = s.cloud.ring[n];
    ASSERT_LT(ring, expected.size());
    worst[ring] = std::max(worst[ring], std::abs(elevation - expected[ring]));
    ++count[ring];
  }
  for (std::size_t r = 0; r < expected.size(); ++r) {
    EXPECT_LT(worst[r], 0.01) << GetParam() << " ring " << r;
    EXPECT_EQ(count[r], std::size_t(s.sensor.sequences_per_sweep())) << GetParam() << " ring " << r;
  }
}

TEST_P(SensorGeometry, PointTimesAndAzimuthsFollowTheFiringSchedule) {
  const RoomSweep s = sweep_in_room(GetParam());
  const int lasers = int(s.sensor.ring_count());
  // Whole firing sequences in a 10 Hz sweep: 0.1 s / 46.08, 55.296 and 48 us.
  const int sequences = GetParam() == "hdl32e" ? 2170 : GetParam() == "vlp16" ? 1808 : 2083;
  EXPECT_EQ(s.sensor.sequences_per_sweep(), sequences);
  ASSERT_EQ(s.cloud.size(), std::size_t(sequences) * lasers) << "every beam returns in the room";
  double worst_time = 0.0, worst_azimuth = 0.0;
  for (std::size_t n = 0; n < s.cloud.size(); ++n) {
    const int q = int(n / lasers), l = int(n % lasers);
    const double t = manual_firing_time(GetParam(), q, l);
    worst_time = std::max(worst_time, std::abs(double(s.cloud.time[n]) - t));
    // Clockwise from forward seen from above, one turn per 0.1 s.
    const Vec3f& p = s.cloud.points[n];
    const double clockwise = std::atan2(-double(p.y), double(p.x)) * kDeg;
    const double expected = std::remainder(3600.0 * t, 360.0);
    worst_azimuth = std::max(worst_azimuth, std::abs(std::remainder(clockwise - expected, 360.0)));
  }
  EXPECT_LT(worst_time, 1e-8) << "seconds";
  EXPECT_LT(worst_azimuth, 0.01) << "degrees";
}

INSTANTIATE_TEST_SUITE_P(AllSensors, SensorGeometry, ::testing::Values("hdl32e", "vlp16", "hdl64e"));

}  // namespace
}  // namespace canyon::sim
