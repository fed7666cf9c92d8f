#include "tests/bench/matrix_fixture.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "tests/support/test_data.hpp"

namespace canyon::bench::test {

Output shell(const std::string& command) {
  Output out{0, ""};
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  std::array<char, 4096> buffer;
  while (p && fgets(buffer.data(), buffer.size(), p)) out.text += buffer.data();
  out.status = p ? pclose(p) : -1;
  return out;
}

std::string canyon_program() { return (canyon::test::bin_dir() / "canyon").string(); }

const std::filesystem::path& short_drive() {
  static const std::filesystem::path dir = [] {
    const auto d = canyon::test::temp_dir("bench_drive") / "open_drive";
    const Output o = shell(canyon_program() + " simulate --preset open --frames 10 --seed 4 -o " + d.string());
    if (o.status != 0) throw std::runtime_error("canyon simulate failed: " + o.text);
    return d;
  }();
  return dir;
}

std::string snakemake_problem() {
  const Output o = shell("snakemake --version");
  return o.status == 0 ? "" : "snakemake is not installed (Debian: apt-get install snakemake)";
}

std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  auto cells = [](const std::string& line) {
    std::vector<std::string> c;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) c.push_back(cell);
    if (!line.empty() && line.back() == ',') c.emplace_back();
    return c;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = i < c.size() ? c[i] : "";
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::string> png_files(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::is_directory(dir)) return names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".png") names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool is_nonblank_png(const std::string& python, const std::filesystem::path& path) {
  const std::string script =
      "import sys, matplotlib.image as m; a = m.imread(sys.argv[1]); sys.exit(0 if a.ndim == 3 and a.std() > 0 else 1)";
  return shell(python + " -c '" + script + "' " + path.string()).status == 0;
}

}  // namespace canyon::bench::test
