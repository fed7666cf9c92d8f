// The canyon program end to end: odometry on a generated sequence with ground truth, register, and clear
// errors (non-zero exit, the file named) for bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/registration/methods.hpp"
#include "tests/cli/cli_runner.hpp"
#include "tests/support/synthetic_sequence.hpp"
#include "tools/backends/backend_factory.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

// The README's method table, between its markers.
std::string readme_methods_table() {
  std::ifstream in(std::filesystem::path(CANYON_SOURCE_DIR) / "README.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- methods: canyon methods -->\n", end = "<!-- /methods -->";
  const auto a = text.find(begin), b = text.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return "(no method table in README.md)";
  return text.substr(a + begin.size(), b - a - begin.size());
}

using Result = test::CliResult;
using test::Cli;
using test::contains;

Result run(const std::string& args) { return test::run_canyon(args); }

std::filesystem::path make_sequence(int frames) {
  const auto dir = test::temp_dir("cli_seq");
  test::write_street_sequence(dir, frames);
  return dir;
}

TEST_F(Cli, TheReadmeListsTheRegisteredMethods) {
  const Result r = run("methods");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readme_methods_table(), r.output) << "paste `canyon methods` into README.md between the markers";
  for (const std::string& m : method_names()) EXPECT_NE(r.output.find("`" + m + "`"), std::string::npos) << m;
}

TEST_F(Cli, UnknownMethodAndSearchNamesListTheRegisteredOnes) {
  const Result m = run("register a.pcd b.pcd --method nope");
  EXPECT_NE(m.status, 0);
  EXPECT_NE(m.output.find(method_list()), std::string::npos) << m.output;
  const auto seq = make_sequence(2);
  const Result s = run("odometry " + seq.string() + " --backend cpu --method ndt-omp --ndt-search nope -o " +
                       test::temp_dir("cli_search").string());
  EXPECT_NE(s.status, 0);
  EXPECT_NE(s.output.find("kdtree, direct26, direct7, direct1"), std::string::npos) << s.output;
}

// Numeric flags out of range are short, readable errors: no run that fills the disk, no 309-digit DBL_MAX.
TEST_F(Cli, OutOfRangeNumbersAreReadableErrors) {
  const auto out = test::temp_dir("cli_ranges");
  const Result frames = run("simulate --frames 99999999999999999999 -o " + (out / "sim").string());
  EXPECT_NE(frames.status, 0);
  EXPECT_NE(frames.output.find("1000000"), std::string::npos) << frames.output;
  EXPECT_FALSE(std::filesystem::exists(out / "sim" / "scans"));
  const Result delta = run("bench report " + out.string() + " --delta-meters -1 -o " + (out / "r").string());
  EXPECT_NE(delta.status, 0);
  EXPECT_NE(delta.output.find("finite number of metres"), std::string::npos) << delta.output;
  EXPECT_EQ(delta.output.find("17976931348623"), std::string::npos) << delta.output;
}

TEST_F(Cli, ConfigErrorsNameTheFile) {
  const auto dir = test::temp_dir("cli_config");
  std::ofstream(dir / "huge.json") << R"({"voxel_resolution": 1e400})";
  std::filesystem::create_directories(dir / "folder.json");
  const auto seq = make_sequence(2);
  for (const char* name : {"huge.json", "folder.json"}) {
    const Result r = run("odometry " + seq.string() + " --backend cpu --config " + (dir / name).string() + " -o " +
                         (dir / "out").string());
    EXPECT_NE(r.status, 0) << name;
    EXPECT_NE(r.output.find(std::string("config ") + (dir / name).string()), std::string::npos) << r.output;
  }
}

// The robust kernel from flags lands in summary.json, whose parameters rerun the same poses; a kernel canyon
// lacks is an error listing the ones it has, naming the config file when it comes from one.
TEST_F(Cli, RobustKernelFromFlagsOrConfig) {
  const auto seq = make_sequence(4);
  const auto out = test::temp_dir("cli_kernel");
  Result r = run("odometry " + seq.string() + " --backend cpu --robust-kernel geman-mcclure --kernel-scale 2 -o " +
                 (out / "flags").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "flags" / "summary.json"));
  EXPECT_EQ(s["parameters"]["robust_kernel"]["type"], "geman-mcclure");
  EXPECT_EQ(s["parameters"]["robust_kernel"]["scale"].get<double>(), 2.0);
  r = run("odometry " + seq.string() + " --backend cpu --config " + (out / "flags" / "summary.json").string() +
          " -o " + (out / "config").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto a = read_trajectory(out / "flags" / "poses_kitti.txt", TrajectoryFormat::kKitti);
  const auto b = read_trajectory(out / "config" / "poses_kitti.txt", TrajectoryFormat::kKitti);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a.poses[i].isApprox(b.poses[i], 0.0)) << i;

  r = run("odometry " + seq.string() + " --backend cpu --robust-kernel cauchy -o " + (out / "bad").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("none, huber or geman-mcclure"), std::string::npos) << r.output;
  std::ofstream(out / "bad.json") << R"({"robust_kernel": {"type": "tukey"}})";
  r = run("odometry " + seq.string() + " --backend cpu --config " + (out / "bad.json").string() + " -o " +
          (out / "bad2").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find((out / "bad.json").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'tukey'"), std::string::npos) << r.output;
  r = run("odometry " + seq.string() + " --backend cpu --robust-kernel huber --kernel-scale 0 -o " +
          (out / "bad3").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("robust_kernel.scale"), std::string::npos) << r.output;
}

TEST_F(Cli, OdometryWritesTrajectoriesTimesAndSummary) {
  const auto seq = make_sequence(6);
  const auto out = test::temp_dir("cli_out");
  for (const std::string& method : method_names()) {
    const Result r = run("odometry " + seq.string() + " --backend cpu --method " + method + " -o " + (out / method).string());
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* f : {"poses_kitti.txt", "poses_tum.txt", "frames.csv", "summary.json"})
      EXPECT_TRUE(std::filesystem::exists(out / method / f)) << f;
    const auto est = read_trajectory(out / method / "poses_kitti.txt", TrajectoryFormat::kKitti);
    EXPECT_EQ(est.size(), 6u);
    const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / method / "summary.json"));
    EXPECT_EQ(s["frames"], 6);
    EXPECT_TRUE(s["skipped_frames"].empty());
    EXPECT_EQ(s["parameters"]["method"], method);
    EXPECT_TRUE(s["canyon"].contains("git_revision"));
    // This street runs 1 m a frame along walls and ground with little else: G-ICP's covariances keep the
    // along-street constraint, while NDT's 1 m voxel Gaussians and point-to-point ICP stay near the guess
    // (measured RPE 1.0 m and 0.31 m). Their accuracy is tested on the street scene, the real pair and KITTI.
    if (find_method(method).factor == FactorKind::kGicp) {
      EXPECT_LT(s["accuracy"]["rpe_translation_m"]["rmse"].get<double>(), 0.02) << method;
    }
    EXPECT_TRUE(s["time_ms"].contains("total"));
    // frames.csv: a header and one row per frame.
    std::ifstream csv(out / method / "frames.csv");
    int rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_EQ(rows, 7);
  }
}

TEST_F(Cli, RegisterPrintsTransformAsJson) {
  const auto seq = make_sequence(2);
  const Result r = run("register " + (seq / "scans/000000.pcd").string() + " " + (seq / "scans/000001.pcd").string() +
                    " --backend cpu --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_NEAR(j["T_target_source"][0][3].get<double>(), 1.0, 0.02);
  EXPECT_TRUE(j["converged"].get<bool>());
}

TEST_F(Cli, BadInputNamesTheFileAndFails) {
  const auto dir = test::temp_dir("cli_bad");
  // A missing sequence.
  Result r = run("odometry " + (dir / "nowhere").string() + " -o " + (dir / "o").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("nowhere"), std::string::npos) << r.output;
  // A truncated scan inside a sequence: skipped with a warning (exit 3), or with --strict an error.
  const auto seq = make_sequence(2);
  const auto bad = seq / "scans/000001.pcd";
  std::filesystem::resize_file(bad, std::filesystem::file_size(bad) / 2);
  r = run("odometry " + seq.string() + " --backend cpu -o " + (dir / "o2").string());
  EXPECT_EQ(r.exit_code(), 3) << r.output;
  EXPECT_NE(r.output.find("000001.pcd"), std::string::npos) << r.output;
  r = run("odometry " + seq.string() + " --backend cpu --strict -o " + (dir / "o3").string());
  EXPECT_EQ(r.exit_code(), 1) << r.output;
  EXPECT_NE(r.output.find("000001.pcd"), std::string::npos) << r.output;
  // A scan with too few points for the method, named by its file.
  PointCloud tiny;
  for (int i = 0; i < 5; ++i) tiny.points.push_back({float(i), 1.0f, 0.0f});
  write_scan(dir / "tiny.pcd", tiny);
  r = run("register " + (dir / "tiny.pcd").string() + " " + (dir / "tiny.pcd").string() + " --backend cpu");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("needs at least"), std::string::npos) << r.output;
  r = run("register " + (seq / "scans/000000.pcd").string() + " " + (dir / "tiny.pcd").string() + " --backend cpu");
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(contains(r.output, "source scan " + (dir / "tiny.pcd").string() + ": scan has 5 points")) << r.output;
  // An unknown method and an invalid parameter.
  r = run("register " + (dir / "tiny.pcd").string() + " " + (dir / "tiny.pcd").string() + " --method foo");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("unknown method"), std::string::npos) << r.output;
  r = run("register " + (dir / "tiny.pcd").string() + " " + (dir / "tiny.pcd").string() + " --neighbor-voxels 5");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("neighbor_voxels"), std::string::npos) << r.output;
}

std::size_t lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Scans 2 (truncated), 3 (every point (0, 0, 0)) and 4 (an empty file) of 7 cannot be used.
TEST_F(Cli, UnusableScansAreSkippedAndListed) {
  const auto seq = make_sequence(7);
  const auto truncated = seq / "scans/000002.pcd";
  std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) / 2);
  PointCloud zeros;
  zeros.points.assign(500, {0.0f, 0.0f, 0.0f});
  write_scan(seq / "scans/000003.pcd", zeros);
  std::filesystem::resize_file(seq / "scans/000004.pcd", 0);
  const auto out = test::temp_dir("cli_skipped");
  Result r = run("odometry " + seq.string() + " --backend cpu -o " + (out / "run").string());
  ASSERT_EQ(r.exit_code(), 3) << r.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "run" / "summary.json"));
  ASSERT_EQ(s["skipped_frames"].size(), 3u) << s.dump(2);
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& skipped = s["skipped_frames"][k];
    const std::string file = skipped["frame"];
    EXPECT_EQ(skipped["index"], k + 2);
    EXPECT_TRUE(contains(file, "00000" + std::to_string(k + 2) + ".pcd")) << file;
    EXPECT_TRUE(contains(r.output, "warning: skipped")) << r.output;
    EXPECT_TRUE(contains(r.output, file)) << r.output;
  }
  EXPECT_TRUE(contains(s["skipped_frames"][1]["reason"], "scan has 0 points")) << s.dump(2);
  EXPECT_EQ(s["frames"], 4);
  EXPECT_EQ(lines_of(out / "run" / "poses_kitti.txt"), 4u);
  EXPECT_EQ(lines_of(out / "run" / "frames.csv"), 5u);
  // The ground truth is matched by scan index, so the accuracy stays that of a clean run.
  EXPECT_LT(s["accuracy"]["rpe_translation_m"]["rmse"].get<double>(), 0.05) << s.dump(2);

  // --strict stops at scan 2 with exit code 1, leaving the two frames before it and no summary.
  r = run("odometry " + seq.string() + " --backend cpu --strict -o " + (out / "strict").string());
  EXPECT_EQ(r.exit_code(), 1) << r.output;
  EXPECT_TRUE(contains(r.output, truncated.string())) << r.output;
  EXPECT_EQ(lines_of(out / "strict" / "poses_kitti.txt"), 2u);
  EXPECT_EQ(lines_of(out / "strict" / "poses_tum.txt"), 2u);
  EXPECT_EQ(lines_of(out / "strict" / "frames.csv"), 3u);
  EXPECT_FALSE(std::filesystem::exists(out / "strict" / "summary.json"));
}

TEST_F(Cli, AnOutputFolderThatCannotBeWrittenFailsBeforeTheFirstFrame) {
  const auto seq = make_sequence(2);
  const auto dir = test::temp_dir("cli_unwritable");
  std::ofstream(dir / "a_file") << "not a folder\n";
  const Result r = run("odometry " + seq.string() + " --backend cpu -o " + (dir / "a_file" / "run").string());
  EXPECT_EQ(r.exit_code(), 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot create output directory " + (dir / "a_file" / "run").string())) << r.output;
  EXPECT_FALSE(contains(r.output, "odometry 1/2")) << r.output;
}

// /dev/full opens and then fails every write with ENOSPC, as a full disk does.
TEST_F(Cli, AFullDiskIsAnError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const auto seq = make_sequence(2);
  const auto out = test::temp_dir("cli_full");
  std::filesystem::create_symlink("/dev/full", out / "frames.csv");
  const Result r = run("odometry " + seq.string() + " --backend cpu -o " + out.string());
  EXPECT_EQ(r.exit_code(), 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot write " + (out / "frames.csv").string() + ": No space left on device"))
      << r.output;
}

// One scan and a one-line ground truth: the odometry runs, the accuracy cannot, and says so.
TEST_F(Cli, AnEvaluationThatCannotRunIsReportedAsSkipped) {
  const auto seq = make_sequence(1);
  const auto out = test::temp_dir("cli_one_scan");
  const Result r = run("odometry " + seq.string() + " --backend cpu -o " + out.string());
  ASSERT_EQ(r.exit_code(), 0) << r.output;
  EXPECT_TRUE(contains(r.output, "accuracy skipped: RPE needs at least 2 poses")) << r.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_TRUE(contains(s["accuracy"]["skipped"], "RPE needs at least 2 poses")) << s.dump(2);
  EXPECT_EQ(lines_of(out / "poses_kitti.txt"), 1u);
  EXPECT_EQ(lines_of(out / "frames.csv"), 2u);
}

TEST_F(Cli, OdometryHelpStatesTheExitCodes) {
  const Result r = run("odometry --help");
  EXPECT_EQ(r.exit_code(), 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Exit codes: 0")) << r.output;
  EXPECT_TRUE(contains(r.output, "3 some scans were skipped")) << r.output;
}

TEST_F(Cli, CountsMustBeWholeAndNonNegative) {
  const auto seq = make_sequence(2);
  const std::string scans = (seq / "scans/000000.pcd").string() + " " + (seq / "scans/000001.pcd").string();
  const std::string out = " -o " + test::temp_dir("cli_counts").string();
  for (const std::string& args :
       {"odometry " + seq.string() + out + " --threads -1", "odometry " + seq.string() + out + " --max-frames -1",
        "register " + scans + " --threads -1", "register " + scans + " --threads 1.5",
        "bench --sequences " + seq.string() + out + " --threads -1",
        "bench --sequences " + seq.string() + out + " --max-frames -1"}) {
    const Result r = run(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_TRUE(contains(r.output, "must be a whole number, 0 or more")) << args << "\n" << r.output;
  }
}

TEST_F(Cli, ThreadsAreCappedWithANotice) {
  const auto seq = make_sequence(2);
  const Result r = run("register " + (seq / "scans/000000.pcd").string() + " " + (seq / "scans/000001.pcd").string() +
                       " --backend cpu --threads 100000");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "--threads 100000 capped at")) << r.output;
}

TEST_F(Cli, NanPointsAreDroppedWithAWarning) {
  const auto seq = make_sequence(2);
  PointCloud c = read_scan(seq / "scans/000001.pcd");
  c.points[0] = {NAN, 0.0f, 0.0f};
  c.points[1] = {0.0f, 0.0f, 0.0f};
  write_scan(seq / "scans/000001.pcd", c);
  const Result r = run("register " + (seq / "scans/000000.pcd").string() + " " + (seq / "scans/000001.pcd").string() +
                    " --backend cpu");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("dropped 2"), std::string::npos) << r.output;
}

// A simulated open drive with the sweep's motion distortion on: --deskew keeps every frame within 3 cm
// and 0.1 degrees of the ground truth.
TEST_F(Cli, DeskewedOdometryOnADistortedDrive) {
  const auto dir = test::temp_dir("cli_deskew");
  Result r = run("simulate --preset open --frames 30 --seed 3 -o " + (dir / "drive").string());
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("odometry " + (dir / "drive").string() + " --backend cpu --deskew -o " + (dir / "run").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir / "run" / "summary.json"));
  EXPECT_LT(s["accuracy"]["rpe_translation_m"]["max"].get<double>(), 0.03);
  EXPECT_LT(s["accuracy"]["rpe_rotation_deg"]["max"].get<double>(), 0.1);
  EXPECT_TRUE(s["parameters"]["deskew"].get<bool>());
}

TEST_F(Cli, CudaBackendWithoutGpuIsAClearError) {
  std::string why;
  if (cuda_backend_available(&why)) GTEST_SKIP() << "a GPU is present";
  const auto seq = make_sequence(2);
  const Result r = run("odometry " + seq.string() + " --backend cuda -o " + (seq / "o").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--backend cuda"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace canyon
