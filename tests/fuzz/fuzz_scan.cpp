// read_scan on a file of one extension (CANYON_FUZZ_EXTENSION: .pcd, .ply or .bin), so one source serves the three
// scan formats; the input's own header picks the encoding (PCD ascii, binary, binary_compressed; PLY ascii and
// binary of either byte order).
#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = canyon::fuzz::write_input(data, size, std::string("scan") + CANYON_FUZZ_EXTENSION);
  try {
    canyon::fuzz::check_cloud(canyon::read_scan(path));
  } catch (const canyon::InputError&) {
  }
  return 0;
}
