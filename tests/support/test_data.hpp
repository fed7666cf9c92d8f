#pragma once
// Where the real scans are: $CANYON_DATA, set by the README's test command. Tests that need them call
// CANYON_REQUIRE_DATA(), which skips the test with a printed reason when the data is not there.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace canyon::test {

// Empty when CANYON_DATA is unset or does not exist.
std::filesystem::path data_dir();
// The folder of the canyon program: CANYON_BIN_DIR, else the build tree's bin/.
std::filesystem::path bin_dir();
// A fresh empty directory under the system temp folder.
std::filesystem::path temp_dir(const std::string& name);

}  // namespace canyon::test

#define CANYON_REQUIRE_DATA(sub)                                                                      \
  do {                                                                                                \
    if (::canyon::test::data_dir().empty())                                                           \
      GTEST_SKIP() << "CANYON_DATA is not set (or does not exist): real-scan test skipped";           \
    if (!std::filesystem::exists(::canyon::test::data_dir() / (sub)))                                 \
      GTEST_SKIP() << "CANYON_DATA has no " << (sub) << ": real-scan test skipped";                   \
  } while (0)
