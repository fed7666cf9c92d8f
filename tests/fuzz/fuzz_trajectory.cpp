// The text pose readers on one input: read_trajectory as KITTI and as TUM, the KITTI calibration and a matrix file.
#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = canyon::fuzz::write_input(data, size, "poses.txt");
  for (const auto format : {canyon::TrajectoryFormat::kKitti, canyon::TrajectoryFormat::kTum}) {
    try {
      canyon::fuzz::check_trajectory(canyon::read_trajectory(path, format));
    } catch (const canyon::InputError&) {
    }
  }
  try {
    if (!canyon::read_kitti_calibration(path).matrix().allFinite()) canyon::fuzz::fail("calibration not finite");
  } catch (const canyon::InputError&) {
  }
  try {
    if (!canyon::read_transform(path).matrix().allFinite()) canyon::fuzz::fail("transform not finite");
  } catch (const canyon::InputError&) {
  }
  return 0;
}
