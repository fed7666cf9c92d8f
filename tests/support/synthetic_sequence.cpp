#include "tests/support/synthetic_sequence.hpp"

#include <cstdio>

#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "tests/support/synthetic_scene.hpp"

namespace canyon::test {

void write_street_sequence(const std::filesystem::path& dir, int frames) {
  std::filesystem::create_directories(dir / "scans");
  const SyntheticScene scene = make_street_scene(9);
  Trajectory truth;
  for (int i = 0; i < frames; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(1.0 * i, 0.0, 1.8);
    SweepParams sweep;
    sweep.range_noise = 0.02;
    sweep.seed = 60 + i;
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.pcd", i);
    write_scan(dir / "scans" / name, scan_scene(scene, T, sweep));
    T.translation().z() = 0.0;
    truth.push_back(0.1 * i, T);
  }
  write_trajectory(dir / "groundtruth_kitti.txt", truth, TrajectoryFormat::kKitti);
}

}  // namespace canyon::test
