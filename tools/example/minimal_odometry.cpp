// The library in a dozen lines: odometry over a directory of scans, printing each pose.
// Build it against an installed canyon with find_package(canyon) (see CMakeLists.txt beside it).
#include "core/canyon.hpp"
#include "tools/backends/backend_factory.hpp"
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SEQUENCE_DIR\n", argv[0]);
    return 2;
  }
  try {
    const canyon::Sequence sequence = canyon::open_sequence(argv[1]);
    auto backend = canyon::make_backend(canyon::BackendKind::kAuto);
    canyon::OdometryParams params;  // G-ICP, 0.25 m leaf, k = 10, 1 m correspondences
    canyon::Odometry odometry(*backend, params);
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      const canyon::FrameResult r = odometry.add_frame(sequence.read(i), sequence.stamps[i]);
      const Eigen::Vector3d t = r.T_world_frame.translation();
      std::printf("%zu %.6f %.4f %.4f %.4f %d\n", r.index, r.stamp, t.x(), t.y(), t.z(), r.registration.iterations);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
