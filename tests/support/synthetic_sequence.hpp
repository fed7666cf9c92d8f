#pragma once
#include <filesystem>

namespace canyon::test {

// A sequence directory of `frames` sweeps of the synthetic street, one metre apart along x with 2 cm range
// noise, with groundtruth_kitti.txt (the first pose at the identity).
void write_street_sequence(const std::filesystem::path& dir, int frames);

}  // namespace canyon::test
