#pragma once
// What the matrix tests share: running programs, one short simulated drive, and reading a report back.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace canyon::bench::test {

struct Output {
  int status;
  std::string text;  // stdout and stderr
};

// Runs a shell command line.
Output shell(const std::string& command);

std::string canyon_program();

// A simulated `open` drive of a few frames with ground truth and factors, made once per test binary.
const std::filesystem::path& short_drive();

// Empty when snakemake runs; else why not.
std::string snakemake_problem();

// The rows of a CSV file, each a map from the header's names to the cells.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path);

// The names of the .png files in a folder, sorted.
std::vector<std::string> png_files(const std::filesystem::path& dir);

// True when `python` reads the file as an image whose pixels are not all alike.
bool is_nonblank_png(const std::string& python, const std::filesystem::path& path);

}  // namespace canyon::bench::test
