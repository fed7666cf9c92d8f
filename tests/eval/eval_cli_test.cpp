// The canyon binary's eval subcommand end to end. The CLI is assembled from every subcommand, so
// these tests skip until the binary exists.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

#define CANYON_REQUIRE_BINARY()                                                                             \
  do {                                                                                                      \
    if (!std::filesystem::exists(test::bin_dir() / "canyon"))                                               \
      GTEST_SKIP() << "no canyon binary in " << test::bin_dir() << " (the CLI is not assembled yet)";       \
  } while (0)

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

// Runs the canyon binary with `args`, capturing stdout (and stderr, when asked).
CommandRun run_canyon(const std::string& args, bool with_stderr = false) {
  const std::string command =
      "timeout 30 " + (test::bin_dir() / "canyon").string() + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
  CommandRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer;
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string evo_file(const std::string& name) { return (test::data_dir() / "evo_trajectories" / name).string(); }

TEST(EvalCli, JsonApeOfKitti00MatchesEvo) {
  CANYON_REQUIRE_DATA("evo_trajectories");
  CANYON_REQUIRE_BINARY();
  const CommandRun r = run_canyon("eval ape --ref " + evo_file("KITTI_00_gt.txt") + " --est " + evo_file("KITTI_00_ORB.txt") +
                           " --align se3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("pairs").get<std::size_t>(), 4541u);
  EXPECT_NEAR(j.at("statistics").at("rmse").get<double>(), 1.3034497145650565, 1.3034497145650565 * 1e-6);
}

TEST(EvalCli, FailuresNameTheFileAndExitNonZero) {
  CANYON_REQUIRE_DATA("evo_trajectories");
  CANYON_REQUIRE_BINARY();
  const std::string missing = evo_file("no_such_trajectory.txt");
  const CommandRun absent = run_canyon("eval rpe --ref " + evo_file("KITTI_00_gt.txt") + " --est " + missing, true);
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_NE(absent.output.find(missing), std::string::npos) << absent.output;

  // A TUM file read as KITTI: the message names the file and the line.
  const std::string tum = evo_file("fr2_desk_ORB.txt");
  const CommandRun wrong_format = run_canyon("eval ape --ref " + tum + " --est " + tum, true);
  EXPECT_NE(wrong_format.exit_code, 0);
  EXPECT_NE(wrong_format.output.find(tum), std::string::npos) << wrong_format.output;
}

// A frame delta beyond size_t's range once became a step of 0 and the pair walk never ended; `timeout`
// turns a hang into a failure.
TEST(EvalCli, UnusableFrameDeltasAreErrorsNamingTheDelta) {
  CANYON_REQUIRE_BINARY();
  const auto dir = test::temp_dir("eval_cli_delta");
  const std::string line = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  std::ofstream(dir / "poses.txt") << line << line << line;
  const std::string files = " --ref " + (dir / "poses.txt").string() + " --est " + (dir / "poses.txt").string();
  for (const std::string& delta : {"1e20", "18446744073709551616", "4", "0", "-1", "nan", "inf"}) {
    const CommandRun r = run_canyon("eval rpe" + files + " --delta " + delta, true);
    EXPECT_EQ(r.exit_code, 1) << delta << ": " << r.output;
    EXPECT_NE(r.output.find("delta"), std::string::npos) << delta << ": " << r.output;
  }
  const CommandRun huge = run_canyon("eval rpe" + files + " --delta 1e20", true);
  EXPECT_NE(huge.output.find("delta 1e+20 frames"), std::string::npos) << huge.output;
  EXPECT_NE(huge.output.find("3 poses"), std::string::npos) << huge.output;
  const CommandRun nan = run_canyon("eval rpe" + files + " --delta nan", true);
  EXPECT_NE(nan.output.find("--delta nan"), std::string::npos) << nan.output;
}

// Numeric flags out of range are refused by the command line (CLI11's exit codes, 100 and up) with the
// flag and the value, before any file is read.
TEST(EvalCli, OutOfRangeAssociationAndAlignmentFlagsAreRefused) {
  CANYON_REQUIRE_BINARY();
  const auto dir = test::temp_dir("eval_cli_flags");
  std::ofstream(dir / "poses.txt") << "0.0 0 0 0 0 0 0 1\n0.1 1 0 0 0 0 0 1\n0.2 2 1 0 0 0 0 1\n";
  const std::string files =
      " --format tum --ref " + (dir / "poses.txt").string() + " --est " + (dir / "poses.txt").string();
  for (const auto& [flags, message] : {std::pair<std::string, std::string>{"--t-max-diff -1", "--t-max-diff: must be 0 s or more"},
                                       {"--t-offset nan", "--t-offset: must be a finite number"},
                                       {"--align se3 --n-to-align -3", "--n-to-align: must be a whole number"}}) {
    const CommandRun r = run_canyon("eval ape" + files + " " + flags, true);
    EXPECT_GE(r.exit_code, 100) << flags << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << flags << ": " << r.output;
  }
  EXPECT_EQ(run_canyon("eval ape" + files + " --t-max-diff 0.02 --t-offset 0").exit_code, 0);
}

}  // namespace
}  // namespace canyon
