// A real sensor standing still (nebula_sensor_frames/vlp16_5frames: a VLP-16 indoors, 5 sweeps, ranges up to
// 14.6 m) must not drift. G-ICP with the defaults stays within 2.1 mm and 0.043 deg of where it started.
// VGICP's default 1 m voxels are coarse for a room this size: each registration lands 3-9 mm off and the fourth
// frame is 14.3 mm and 0.2 deg from the start, a bias of the voxels' size against the scene's, not of the
// method; at 0.25 m (the room's scale; KISS-ICP's max range / 100 would give 0.15 m) it is 2.6 mm and 0.027 deg.
#include <gtest/gtest.h>

#include "core/io/sequence.hpp"
#include "core/math/se3.hpp"
#include "core/odometry/odometry.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

struct Drift {
  double worst_mm = 0.0, worst_deg = 0.0;  // the farthest any frame got from the first
};

Drift stand_still(const std::string& method, float voxel_resolution) {
  const Sequence sequence = open_sequence(test::data_dir() / "nebula_sensor_frames/vlp16_5frames");
  EXPECT_EQ(sequence.size(), 5u);
  OdometryParams params;
  params.method = method;
  if (voxel_resolution > 0) params.voxel_resolution = voxel_resolution;
  cpu::CpuBackend backend(2);
  Odometry odometry(backend, params);
  Drift d;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const FrameResult r = odometry.add_frame(sequence.read(k), sequence.stamps[k]);
    EXPECT_NE(r.health.verdict, FrameVerdict::kFailed) << method << " frame " << k << ": " << r.health.reason;
    d.worst_mm = std::max(d.worst_mm, 1000.0 * translation_norm(r.T_world_frame));
    d.worst_deg = std::max(d.worst_deg, rotation_angle(r.T_world_frame) * 180.0 / M_PI);
  }
  std::printf("[%s, voxels %.2f m] farthest from the start: %.2f mm, %.4f deg\n", method.c_str(),
              voxel_resolution > 0 ? voxel_resolution : OdometryParams{}.voxel_resolution, d.worst_mm, d.worst_deg);
  return d;
}

TEST(RealStationary, GicpStaysWhereTheSensorStands) {
  CANYON_REQUIRE_DATA("nebula_sensor_frames/vlp16_5frames");
  const Drift d = stand_still("gicp", 0.0f);
  EXPECT_LT(d.worst_mm, 3.0);
  EXPECT_LT(d.worst_deg, 0.08);
}

TEST(RealStationary, VgicpAtTheRoomsScaleStaysWithinMillimetres) {
  CANYON_REQUIRE_DATA("nebula_sensor_frames/vlp16_5frames");
  const Drift coarse = stand_still("vgicp", 0.0f);
  const Drift fine = stand_still("vgicp", 0.25f);
  EXPECT_LT(fine.worst_mm, 0.5 * coarse.worst_mm) << "the voxel size no longer explains the default's offset";
  EXPECT_LT(fine.worst_mm, 4.0);
  EXPECT_LT(fine.worst_deg, 0.05);
}

}  // namespace
}  // namespace canyon
