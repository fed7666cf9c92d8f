// The small matrix (two methods, one short simulated drive, CPU) through `canyon bench` and through the
// Snakemake workflow on 2 local cores: the same accuracy, timing columns in both, the same figures. And the
// workflow's Slurm profile, dry-run with a stand-in sbatch on PATH.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tools/backends/backend_factory.hpp"
#include "tests/bench/matrix_fixture.hpp"
#include "tests/support/test_data.hpp"
#include "tools/bench/renderer.hpp"

namespace canyon::bench {
namespace {

using test::shell;
namespace fs = std::filesystem;

const char* const kAccuracyColumns[] = {"rpe_t_rmse_m", "rpe_t_mean_m", "rpe_r_rmse_deg",  "rpe_r_mean_deg",
                                        "ape_rmse_m",   "ape_mean_m",   "kitti_t_percent", "consistency_m"};
const char* const kTimingColumns[] = {"max_ms", "min_ms", "mean_ms", "median_ms", "p99_ms", "outliers"};

struct BenchRun {
  fs::path report;
  test::Output output;
};

// `canyon bench` over the matrix, once per test binary.
const BenchRun& bench_run() {
  static const BenchRun run = [] {
    const fs::path report = canyon::test::temp_dir("bench_report") / "report";
    return BenchRun{report, shell(test::canyon_program() +
                                  " bench --methods gicp,vgicp --backends cpu,cuda --threads 1 "
                                  "--sequences " +
                                  test::short_drive().string() + " -o " + report.string())};
  }();
  return run;
}

void write_workflow_config(const fs::path& path, const fs::path& report, const std::string& backends,
                           bool assume_backends, int max_frames) {
  std::ofstream(path) << "canyon: " << test::canyon_program() << "\nsequences: [" << test::short_drive().string()
                      << "]\nmethods: [gicp, vgicp]\nbackends: [" << backends << "]\nreport: " << report.string()
                      << "\nthreads: 1\nmax_frames: " << max_frames
                      << "\nassume_backends: " << (assume_backends ? "true" : "false") << "\n";
}

std::string snakemake(const std::string& args, const fs::path& config, const fs::path& workdir) {
  return "snakemake -s " + std::string(CANYON_BENCH_WORKFLOW) + "/Snakefile --configfile " + config.string() +
         " --directory " + workdir.string() + " " + args;
}

class BenchMatrix : public testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(test::canyon_program())) GTEST_SKIP() << "canyon binary not built";
  }
  static std::string renderer_problem() { return bench::renderer_problem(find_renderer()); }
};

TEST_F(BenchMatrix, BenchWritesTablesSummaryAndFigures) {
  if (const std::string why = renderer_problem(); !why.empty()) GTEST_SKIP() << why;
  const BenchRun& run = bench_run();
  ASSERT_EQ(run.output.status, 0) << run.output.text;
  if (!cuda_backend_available()) EXPECT_NE(run.output.text.find("skipping backend cuda"), std::string::npos);
  EXPECT_NE(run.output.text.find("[2/2] vgicp/cpu"), std::string::npos) << "progress per job";
  EXPECT_NE(run.output.text.find("2/2 runs, 20/20 frames"), std::string::npos) << "progress overall";

  const auto accuracy = test::read_csv(run.report / "accuracy.csv");
  ASSERT_EQ(accuracy.size(), 2u);
  EXPECT_EQ(accuracy[0].at("method"), "gicp");
  EXPECT_EQ(accuracy[1].at("method"), "vgicp");
  for (const auto& row : accuracy) {
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_LT(std::stod(row.at("rpe_t_rmse_m")), 0.3) << row.at("method");  // distorted scans, no deskew
    EXPECT_EQ(row.at("kitti_t_percent"), "") << "a 10-frame drive is shorter than 100 m";
  }
  EXPECT_EQ(test::read_csv(run.report / "timing.csv").size(), 12u);  // 2 runs x 6 stages

  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(run.report / "summary.json"));
  EXPECT_TRUE(summary["canyon"].contains("version"));
  const auto& sequence = summary["sequences"][0];
  EXPECT_EQ(sequence["factors_source"], "factors.csv");
  EXPECT_EQ(sequence["factors"]["mask_elevation_deg"].size(), 9u);
  EXPECT_EQ(sequence["runs"][0]["per_frame"]["rpe_translation_m"].size(), 9u);
  EXPECT_EQ(sequence["runs"][0]["parameters"]["method"], "gicp");
  EXPECT_TRUE(sequence["runs"][0]["boxplots"].contains("rpe_translation_m"));

  std::vector<std::string> listed;
  for (const auto& f : summary["figures"]) listed.push_back(fs::path(f["file"].get<std::string>()).filename().string());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, test::png_files(run.report / "figures"));
  EXPECT_EQ(listed.size(), 6u);
  for (const auto& name : listed) {
    EXPECT_TRUE(test::is_nonblank_png(find_renderer().python, run.report / "figures" / name)) << name;
  }
  std::ifstream md(run.report / "tables.md");
  const std::string tables((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(tables.find("| gicp | cpu | 10 |"), std::string::npos) << tables;
  EXPECT_NE(tables.find("| vgicp | cpu | total |"), std::string::npos) << tables;
}

TEST_F(BenchMatrix, WorkflowOnTwoCoresGivesTheSameReport) {
  if (const std::string why = test::snakemake_problem(); !why.empty()) GTEST_SKIP() << why;
  if (const std::string why = renderer_problem(); !why.empty()) GTEST_SKIP() << why;
  const BenchRun& bench = bench_run();
  ASSERT_EQ(bench.output.status, 0) << bench.output.text;

  const fs::path dir = canyon::test::temp_dir("bench_workflow");
  const fs::path report = dir / "report";
  write_workflow_config(dir / "config.yaml", report, "cpu, cuda", false, 0);
  const test::Output wf = shell(snakemake("--cores 2", dir / "config.yaml", dir / "work"));
  ASSERT_EQ(wf.status, 0) << wf.text;

  const auto a = test::read_csv(bench.report / "accuracy.csv");
  const auto b = test::read_csv(report / "accuracy.csv");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const char* key : {"sequence", "method", "backend", "status", "frames", "ape_alignment"})
      EXPECT_EQ(a[i].at(key), b[i].at(key)) << key;
    for (const char* key : kAccuracyColumns) {
      ASSERT_EQ(a[i].at(key).empty(), b[i].at(key).empty()) << key;
      if (!a[i].at(key).empty()) EXPECT_NEAR(std::stod(a[i].at(key)), std::stod(b[i].at(key)), 1e-9) << key;
    }
  }
  const auto ta = test::read_csv(bench.report / "timing.csv");
  const auto tb = test::read_csv(report / "timing.csv");
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].at("stage"), tb[i].at("stage"));
    for (const char* key : kTimingColumns) {
      EXPECT_FALSE(ta[i].at(key).empty()) << key;
      EXPECT_FALSE(tb[i].at(key).empty()) << key;
    }
  }
  const auto figures = test::png_files(report / "figures");
  EXPECT_EQ(figures, test::png_files(bench.report / "figures"));
  for (const auto& name : figures) {
    EXPECT_TRUE(test::is_nonblank_png(find_renderer().python, report / "figures" / name)) << name;
  }
}

TEST_F(BenchMatrix, SlurmProfileDryRunListsTheJobsItWouldSubmit) {
  if (const std::string why = test::snakemake_problem(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = canyon::test::temp_dir("bench_slurm");
  const fs::path log = dir / "sbatch.log";
  // The stand-in records a submission and answers with a job id; a dry run must not call it.
  fs::create_directories(dir / "bin");
  std::ofstream(dir / "bin" / "sbatch") << "#!/bin/sh\necho \"$@\" >> " << log.string() << "\necho 4242\n";
  fs::permissions(dir / "bin" / "sbatch", fs::perms::owner_all);
  write_workflow_config(dir / "config.yaml", dir / "report", "cpu, cuda", true, 3);
  const std::string profile = "--profile " + std::string(CANYON_BENCH_WORKFLOW) + "/profiles/slurm";
  const std::string path = "PATH=" + (dir / "bin").string() + ":$PATH ";

  const test::Output dry = shell(path + snakemake("-n " + profile, dir / "config.yaml", dir / "work"));
  ASSERT_EQ(dry.status, 0) << dry.text;
  EXPECT_NE(dry.text.find("odometry            4"), std::string::npos) << dry.text;
  EXPECT_NE(dry.text.find("bench_report        1"), std::string::npos) << dry.text;
  for (const char* run : {"--method gicp --backend cpu", "--method gicp --backend cuda", "--method vgicp --backend cpu",
                          "--method vgicp --backend cuda"}) {
    EXPECT_NE(dry.text.find(run), std::string::npos) << run;
  }
  EXPECT_NE(dry.text.find("slurm_extra=--gres=gpu:1"), std::string::npos) << "cuda runs ask for a GPU";
  EXPECT_NE(dry.text.find("--max-frames 3"), std::string::npos) << "the config reaches the runs";
  EXPECT_NE(dry.text.find(" bench report "), std::string::npos);
  EXPECT_FALSE(fs::exists(log)) << "a dry run submits nothing";
}

TEST_F(BenchMatrix, RealScansWithoutGroundTruthGetAConsistencyScore) {
  CANYON_REQUIRE_DATA("fast_gicp_pair");
  const fs::path report = canyon::test::temp_dir("bench_pair") / "report";
  const test::Output o =
      shell(test::canyon_program() + " bench --methods gicp --backends cpu --no-figures --sequences " +
            (canyon::test::data_dir() / "fast_gicp_pair").string() + " -o " + report.string());
  ASSERT_EQ(o.status, 0) << o.text;
  const auto rows = test::read_csv(report / "accuracy.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("rpe_t_rmse_m"), "");
  EXPECT_GT(std::stod(rows[0].at("consistency_m")), 0.0);
  EXPECT_LT(std::stod(rows[0].at("consistency_m")), 0.2);  // an HDL-32E's rings are sparse at range
  EXPECT_TRUE(test::png_files(report / "figures").empty());
}

TEST_F(BenchMatrix, UnknownMethodsAndBackendsAreClearErrors) {
  const std::string out = " -o " + (canyon::test::temp_dir("bench_bad") / "r").string();
  const std::string seq = " --sequences /nonexistent" + out;
  const test::Output method = shell(test::canyon_program() + " bench --methods gicp,nope" + seq);
  EXPECT_NE(method.status, 0);
  EXPECT_NE(method.text.find("unknown method 'nope' (known: "), std::string::npos) << method.text;
  const test::Output backend = shell(test::canyon_program() + " bench --backends tpu" + seq);
  EXPECT_NE(backend.status, 0);
  EXPECT_NE(backend.text.find("unknown backend 'tpu'"), std::string::npos) << backend.text;
  const test::Output sequence = shell(test::canyon_program() + " bench --methods gicp --backends cpu" + seq);
  EXPECT_NE(sequence.status, 0);
  EXPECT_NE(sequence.text.find("/nonexistent"), std::string::npos) << sequence.text;
  const test::Output runs = shell(test::canyon_program() + " bench report /nonexistent" + out);
  EXPECT_NE(runs.status, 0);
  EXPECT_NE(runs.text.find("/nonexistent: not a run directory"), std::string::npos) << runs.text;
}

}  // namespace
}  // namespace canyon::bench
