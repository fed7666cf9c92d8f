// A recording of one extension (CANYON_FUZZ_EXTENSION: .bag or .pcap): open_recording, every frame read, then
// inspect_recording, which reports even on recordings a run would refuse.
#include <dlfcn.h>

#include <cmath>

#include "core/io/recording.hpp"
#include "core/types/error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#ifdef CANYON_FUZZ_PRELOAD
// rosbag_storage loads this plugin for every bag it opens and unloads it at close; loaded here for good, each open
// finds it mapped and a run takes a third of the time.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (dlopen(CANYON_FUZZ_PRELOAD, RTLD_NOW | RTLD_NODELETE) == nullptr) canyon::fuzz::fail(dlerror());
  return 0;
}
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = canyon::fuzz::write_input(data, size, std::string("recording") + CANYON_FUZZ_EXTENSION);
  try {
    const auto recording = canyon::open_recording(path);
    const std::vector<double>& stamps = recording->stamps();
    for (std::size_t i = 0; i < recording->size(); ++i) {
      if (!std::isfinite(stamps[i]) || (i > 0 && stamps[i] < stamps[i - 1])) {
        canyon::fuzz::fail("stamp " + std::to_string(i) + " is not finite or decreases");
      }
      try {
        canyon::fuzz::check_cloud(recording->read(i));
      } catch (const canyon::InputError&) {  // one bad frame fails alone; the others must still read
      }
    }
  } catch (const canyon::InputError&) {
  }
  try {
    canyon::inspect_recording(path);
  } catch (const canyon::InputError&) {
  }
  return 0;
}
