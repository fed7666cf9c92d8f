// A sequence directory of three scans whose times.txt is the input, opened with open_sequence.
#include <cmath>

#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/types/error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

constexpr std::size_t kScans = 3;

// The scans are written once per process; only times.txt changes between inputs.
const std::filesystem::path& sequence_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = canyon::fuzz::scratch_dir() / "sequence";
    std::filesystem::create_directories(d);
    canyon::PointCloud cloud;
    cloud.points = {{1, 2, 3}, {4, 5, 6}};
    for (std::size_t i = 0; i < kScans; ++i) canyon::write_kitti_bin(d / (std::to_string(i) + ".bin"), cloud);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& dir = sequence_dir();
  canyon::fuzz::write_input(data, size, "sequence/times.txt");
  try {
    const canyon::Sequence seq = canyon::open_sequence(dir);
    if (seq.stamps.size() != kScans) canyon::fuzz::fail("times.txt gave " + std::to_string(seq.stamps.size()) + " stamps");
    for (std::size_t i = 0; i < kScans; ++i) {
      if (!std::isfinite(seq.stamps[i]) || (i > 0 && !(seq.stamps[i] > seq.stamps[i - 1]))) {
        canyon::fuzz::fail("stamp " + std::to_string(i) + " is not finite or not after the previous one");
      }
    }
  } catch (const canyon::InputError&) {
  }
  return 0;
}
