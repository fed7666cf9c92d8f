// canyon odometry's files as the run goes: every finished frame is on disk before the next one starts,
// a folder that cannot be written fails before the first frame, and a write error is an error.
#include <gtest/gtest.h>

#include <fstream>

#include "core/io/trajectory_io.hpp"
#include "core/odometry/run_outputs.hpp"
#include "core/types/error.hpp"
#include "cpu/cpu_backend.hpp"
#include "tests/support/synthetic_sequence.hpp"
#include "tests/support/test_data.hpp"

namespace canyon {
namespace {

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::size_t lines_of(const std::filesystem::path& path) {
  const std::string text = text_of(path);
  return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(RunOutputs, EveryFrameIsOnDiskBeforeTheNextStarts) {
  const auto seq = test::temp_dir("run_outputs_seq");
  test::write_street_sequence(seq, 4);
  const Sequence sequence = open_sequence(seq);
  const auto out = test::temp_dir("run_outputs_out") / "run";
  cpu::CpuBackend backend(2);
  RunWriter writer(out);
  std::size_t written = 0;
  RunOptions options;
  options.on_frame = [&](const FrameResult& frame) {
    writer.add(frame);
    ++written;
    EXPECT_EQ(lines_of(out / "poses_kitti.txt"), written);
    EXPECT_EQ(lines_of(out / "poses_tum.txt"), written);
    EXPECT_EQ(lines_of(out / "frames.csv"), written + 1);  // and the header
  };
  const SequenceRun run = run_sequence(sequence, backend, OdometryParams{}, options);
  EXPECT_EQ(written, 4u);
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
  const RunAccuracy accuracy = evaluate_run_accuracy(sequence, run);
  writer.finish(make_summary({seq.string(), "cpu", 2, OdometryParams{}}, run, accuracy));
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  // The poses as write_trajectory writes the whole trajectory.
  write_trajectory(out / "whole_kitti.txt", run.trajectory, TrajectoryFormat::kKitti);
  write_trajectory(out / "whole_tum.txt", run.trajectory, TrajectoryFormat::kTum);
  EXPECT_EQ(text_of(out / "poses_kitti.txt"), text_of(out / "whole_kitti.txt"));
  EXPECT_EQ(text_of(out / "poses_tum.txt"), text_of(out / "whole_tum.txt"));
}

TEST(RunOutputs, AFolderThatCannotBeCreatedFailsAtOnce) {
  const auto dir = test::temp_dir("run_outputs_file");
  std::ofstream(dir / "a_file") << "not a folder\n";
  const std::string message = error_of([&] { RunWriter writer(dir / "a_file" / "run"); });
  EXPECT_NE(message.find("cannot create output directory " + (dir / "a_file" / "run").string()), std::string::npos)
      << message;
}

// /dev/full takes the open and fails every write with ENOSPC: a full disk.
TEST(RunOutputs, AFullDiskIsAnError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const char* name : {"poses_kitti.txt", "poses_tum.txt", "frames.csv"}) {
    const auto out = test::temp_dir("run_outputs_full");
    std::filesystem::create_symlink("/dev/full", out / name);
    const std::string message = error_of([&] {
      RunWriter writer(out);
      writer.add(FrameResult{});
    });
    EXPECT_NE(message.find("cannot write " + (out / name).string()), std::string::npos) << message;
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace canyon
