// The per-frame factors: motion difference (Eq. 33), moving share (Eq. 34) and mask elevation (Eq. 35),
// on cases with known answers and on simulated frames.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/se3.hpp"
#include "tools/sim/factors.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = so3_exp(Eigen::Vector3d(0.1, -0.2, 1.3));
  T.translation() = Eigen::Vector3d(120.0, -35.0, 4.0);
  return T;
}

TEST(Factors, PureTranslationGivesItsLength) {
  const Eigen::Isometry3d T = some_pose();
  for (const double speed : {0.5, 8.0, 25.0}) {
    const double dt = 0.1;
    const Eigen::Vector3d v = speed * Eigen::Vector3d(0.6, 0.8, 0.0);
    Eigen::Isometry3d next = T;
    next.translation() += v * dt;  // world-frame translation, no rotation
    EXPECT_NEAR(motion_difference(T, next), (v * dt).norm(), 1e-12);
    next = T * Eigen::Translation3d(v * dt);  // the same in the body frame
    EXPECT_NEAR(motion_difference(T, next), (v * dt).norm(), 1e-12);
  }
}

TEST(Factors, PureRotationGivesItsAngleAndScrewMotionItsTwistNorm) {
  const Eigen::Isometry3d T = some_pose();
  Eigen::Isometry3d turned = T;
  turned.linear() = T.linear() * so3_exp(Eigen::Vector3d(0.0, 0.0, 0.05));
  EXPECT_NEAR(motion_difference(T, turned), 0.05, 1e-12);
  Vector6d xi;
  xi << 0.01, -0.02, 0.04, 0.9, 0.1, -0.05;  // rho = V^-1 t is the tangent's translation part
  EXPECT_NEAR(motion_difference(T, T * se3_exp(xi)), xi.norm(), 1e-9);
}

TEST(Factors, FlatWallRisesToAtanOfHeightOverDistanceTimesCosine) {
  const double d = 20.0, h = 30.0, half_length = 200.0;
  const Eigen::Vector3d sensor(5.0, -3.0, 1.8);
  // A thin wall facing the sensor along +x, its top h above the sensor.
  const std::vector<BuildingBox> wall = {
      {sensor.x() + d, sensor.y() - half_length, sensor.x() + d + 0.5, sensor.y() + half_length, sensor.z() + h}};
  const std::array<double, 360> e = skyline_elevations(wall, sensor);
  double sum = 0.0;
  for (int k = 0; k < 360; ++k) {
    const double phi = std::remainder(double(k), 360.0) / kDeg;  // from the wall's normal
    const bool faces = std::cos(phi) > 0;
    const bool within_wall = faces && std::abs(d * std::tan(phi)) <= half_length;
    const bool within_range = faces && d / std::cos(phi) <= kSkylineRange;
    const double expected = within_wall && within_range ? std::atan(h * std::cos(phi) / d) * kDeg : 0.0;
    EXPECT_NEAR(e[k], expected, 1e-9) << "azimuth " << k;
    sum += expected;
  }
  EXPECT_NEAR(mask_elevation_deg(wall, sensor), sum / 360.0, 1e-9);
  EXPECT_GT(e[0], 56.0);  // atan(30 / 20) = 56.3 degrees straight ahead
}

TEST(Factors, BuildingsBelowTheSensorOrBeyondRangeDoNotMask) {
  const Eigen::Vector3d sensor(0.0, 0.0, 10.0);
  const std::vector<BuildingBox> low = {{10, -5, 15, 5, 9.0}};
  const std::vector<BuildingBox> far = {{101, -50, 110, 50, 200.0}};
  EXPECT_EQ(mask_elevation_deg(low, sensor), 0.0);
  EXPECT_EQ(mask_elevation_deg(far, sensor), 0.0);
}

TEST(Factors, MovingShareIsTheFlaggedFractionOnTrafficAndCanyonsMaskMore) {
  double mask[2] = {0, 0};
  for (const Preset preset : {Preset::kCanyon, Preset::kOpen}) {
    SimulationOptions options;
    options.preset = preset;
    options.frames = 1;
    options.seed = 9;
    Simulation sim(options);
    const Frame frame = sim.simulate_frame(0);
    std::size_t flagged = 0;
    for (std::size_t n = 0; n < frame.cloud.size(); ++n) {
      const auto label = PointLabel(frame.cloud.label[n]);
      const bool traffic = label == PointLabel::kBus || label == PointLabel::kTruck || label == PointLabel::kPedestrian;
      if (frame.cloud.moving[n]) {
        ++flagged;
        EXPECT_TRUE(traffic || label == PointLabel::kCar) << "moving point labelled " << int(label);
      } else {
        EXPECT_FALSE(traffic) << "a bus, truck or pedestrian point not flagged moving";
      }
    }
    EXPECT_DOUBLE_EQ(frame.record.moving_share, double(flagged) / double(frame.cloud.size()));
    if (preset == Preset::kCanyon) {
      EXPECT_GT(frame.record.moving_share, 0.005) << "heavy traffic";
    }
    mask[preset == Preset::kCanyon ? 0 : 1] = frame.record.mask_elevation_deg;
    std::printf("%s: moving share %.4f, mask elevation %.2f deg, motion difference %.4f\n", preset_name(preset).c_str(),
                frame.record.moving_share, frame.record.mask_elevation_deg, frame.record.motion_difference);
  }
  EXPECT_GT(mask[0], 2.0 * mask[1]) << "towers mask more sky than low-rise";
}

}  // namespace
}  // namespace canyon::sim
