#pragma once
// Runs the built canyon program and captures what it prints, for the end-to-end CLI tests.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/support/test_data.hpp"

namespace canyon::test {

struct CliResult {
  int status;          // as pclose returns it
  std::string output;  // stdout and stderr
  int exit_code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};

inline CliResult run_canyon(const std::string& args) {
  const std::string cmd = (bin_dir() / "canyon").string() + " " + args + " 2>&1";
  CliResult r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (p && fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  r.status = p ? pclose(p) : -1;
  return r;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class Cli : public testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(bin_dir() / "canyon")) GTEST_SKIP() << "canyon binary not built";
  }
};

}  // namespace canyon::test
