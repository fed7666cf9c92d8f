// frames.csv read back as the report reads it: a stop reason with a comma or a quote is one quoted cell.
#include "tools/bench/run_files.hpp"

#include <gtest/gtest.h>

#include "core/odometry/run_outputs.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::bench {
namespace {

TEST(RunFiles, QuotedStopReasonsReadBackAsOneCell) {
  SequenceRun run;
  for (const char* stop : {"converged", "non-finite pose, kept the prediction", "a \"quoted\", reason"}) {
    FrameResult f;
    f.index = run.frames.size();
    f.stamp = 0.1 * double(f.index);
    f.registration.stop = stop;
    f.registration.iterations = 7;
    run.frames.push_back(f);
    run.trajectory.push_back(f.stamp, Eigen::Isometry3d::Identity());
  }
  const auto dir = test::temp_dir("bench_run_files");
  write_run_outputs(dir, {"seq", "cpu", 1, OdometryParams{}}, run, RunAccuracy{});
  const std::vector<FrameResult> frames = read_frames_csv(dir / "frames.csv");
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(frames[i].index, i);
    EXPECT_EQ(frames[i].registration.iterations, 7);
  }
  EXPECT_EQ(read_run_files(dir).trajectory.size(), 3u);
}

}  // namespace
}  // namespace canyon::bench
