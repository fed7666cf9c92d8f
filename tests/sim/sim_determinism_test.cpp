// The same seed and build give byte-identical sequences on 1 and 2 threads: every random number is a
// hash of what it is for, and every file is printed in a fixed format.
#include <gtest/gtest.h>
#include <omp.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/test_data.hpp"
#include "tools/sim/simulator.hpp"

namespace canyon::sim {
namespace {

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::filesystem::path> files_under(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.push_back(std::filesystem::relative(entry.path(), root));
  }
  std::sort(files.begin(), files.end());
  return files;
}

void expect_identical_with_1_and_2_threads(SimulationOptions options, const std::string& name) {
  const auto root = canyon::test::temp_dir("sim_determinism_" + name);
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    options.output = root / std::to_string(threads);
    run_simulation(options);
  }
  omp_set_num_threads(2);
  const auto one = files_under(root / "1"), two = files_under(root / "2");
  ASSERT_EQ(one, two);
  ASSERT_EQ(one.size(), options.frames + 4) << "scans, times.txt, two ground truths, factors.csv";
  for (const auto& file : one) {
    const std::string a = bytes_of(root / "1" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == bytes_of(root / "2" / file)) << file << " differs between 1 and 2 threads";
  }
  std::filesystem::remove_all(root);
}

TEST(Determinism, CanyonDriveIsByteIdenticalOnOneAndTwoThreads) {
  SimulationOptions options;
  options.preset = Preset::kCanyon;
  options.frames = 3;
  options.seed = 11;
  expect_identical_with_1_and_2_threads(options, "canyon");
}

TEST(Determinism, ViaductDriveWithVlp16IsByteIdenticalOnOneAndTwoThreads) {
  SimulationOptions options;
  options.preset = Preset::kViaduct;
  options.sensor = "vlp16";
  options.frames = 2;
  options.seed = 5;
  expect_identical_with_1_and_2_threads(options, "viaduct");
}

TEST(Determinism, DifferentSeedsGiveDifferentDrives) {
  const auto root = canyon::test::temp_dir("sim_seeds");
  SimulationOptions options;
  options.frames = 1;
  for (const uint64_t seed : {1, 2}) {
    options.seed = seed;
    options.output = root / std::to_string(seed);
    run_simulation(options);
  }
  EXPECT_NE(bytes_of(root / "1" / "scans" / "000000.pcd"), bytes_of(root / "2" / "scans" / "000000.pcd"));
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace canyon::sim
