// Numeric flags out of range, one table row per case (issue 15): each runs the canyon program on a generated
// two-scan street and states the exit and a fragment of what it prints. A value with a documented meaning
// (threads 0: OpenMP's default; leaf 0: every point kept) runs; a value out of range is a short error naming
// the flag or the parameter; a leaf that leaves too few points is refused naming the scan.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.hpp"
#include "tests/support/synthetic_sequence.hpp"

namespace canyon {
namespace {

struct FlagRow {
  std::string name;
  std::string args;  // {scans}: target and source scan, {traj}: a KITTI trajectory
  bool succeeds;
  std::string output;  // in what the program prints; {dir}: the street's folder
};

void PrintTo(const FlagRow& row, std::ostream* os) { *os << row.name; }

const std::vector<FlagRow>& rows() {
  static const std::vector<FlagRow> table = {
      {"threads_0_is_the_default", "register {scans} --threads 0", true, "T_target_source"},
      {"threads_minus_1", "register {scans} --threads -1", false, "must be a whole number, 0 or more, not -1"},
      {"threads_10000_capped", "register {scans} --threads 10000", true, "--threads 10000 capped at"},
      {"device_minus_1", "register {scans} --device -1", false, "must be a whole number, 0 or more, not -1"},
      {"device_on_the_cpu", "register {scans} --device 1", false,
       "--device 1 picks a GPU, but --backend cpu runs on the CPU"},
      {"device_0_on_the_cpu", "register {scans} --device 0", true, "T_target_source"},
      {"leaf_0_keeps_every_point", "register {scans} --downsample 0", true, "T_target_source"},
      {"leaf_negative", "register {scans} --downsample -0.5", false, "downsample.leaf must be >= 0"},
      {"leaf_nan", "register {scans} --downsample nan", false, "downsample.leaf must be >= 0"},
      {"leaf_1e9_leaves_a_point_an_octant", "register {scans} --downsample 1e9", false,
       "target scan {dir}/scans/000000.pcd: scan has 8 points after range filter and downsampling"},
      {"voxel_0", "register {scans} --method vgicp --voxel-resolution 0", false, "voxel_resolution must be > 0"},
      {"voxel_negative", "register {scans} --method ndt --voxel-resolution -1", false, "voxel_resolution must be > 0"},
      {"voxel_1e9", "register {scans} --method vgicp --voxel-resolution 1e9", true, "T_target_source"},
      {"eval_delta_0", "eval rpe --ref {traj} --est {traj} --delta 0", false,
       "--delta 0: must be a positive, finite number"},
      {"eval_delta_negative", "eval rpe --ref {traj} --est {traj} --delta -2", false,
       "--delta -2: must be a positive, finite number"},
  };
  return table;
}

std::string replaced(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size())) {
    text.replace(at, key.size(), value);
  }
  return text;
}

class CliFlags : public testing::TestWithParam<FlagRow> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(test::bin_dir() / "canyon")) GTEST_SKIP() << "canyon binary not built";
  }
  // One street for every row.
  static const std::filesystem::path& sequence() {
    static const std::filesystem::path dir = [] {
      const auto d = test::temp_dir("cli_flag_table");
      test::write_street_sequence(d, 2);
      return d;
    }();
    return dir;
  }
};

TEST_P(CliFlags, HaveTheirStatedOutcome) {
  const FlagRow& row = GetParam();
  const auto& seq = sequence();
  std::string args = replaced(row.args, "{scans}",
                              (seq / "scans/000000.pcd").string() + " " + (seq / "scans/000001.pcd").string());
  args = replaced(args, "{traj}", (seq / "groundtruth_kitti.txt").string());
  if (args.rfind("register", 0) == 0) args += " --backend cpu";
  const test::CliResult r = test::run_canyon(args);
  EXPECT_EQ(r.exit_code() == 0, row.succeeds) << args << "\nexit " << r.exit_code() << "\n" << r.output;
  EXPECT_TRUE(test::contains(r.output, replaced(row.output, "{dir}", seq.string()))) << args << "\n" << r.output;
  // The JSON writer prints a non-finite number as null.
  if (row.succeeds) EXPECT_FALSE(test::contains(r.output, "null")) << "a non-finite number: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(Table, CliFlags, testing::ValuesIn(rows()),
                         [](const testing::TestParamInfo<FlagRow>& info) { return info.param.name; });

}  // namespace
}  // namespace canyon
