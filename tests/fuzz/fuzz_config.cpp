// A JSON config file through update_from_file, then validate, as the CLI's --config does.
#include "core/odometry/params.hpp"
#include "core/types/error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = canyon::fuzz::write_input(data, size, "config.json");
  try {
    canyon::OdometryParams params;
    canyon::update_from_file(params, path);
    canyon::validate(params);
  } catch (const canyon::InputError&) {
  }
  return 0;
}
