#include "tools/bench/run_files.hpp"

#include <array>
#include <fstream>
#include <map>

#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"

namespace canyon::bench {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read " + path.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not JSON (" + e.what() + ")");
  }
}

// Cells split at commas outside quotes; a quoted cell (a stop reason with a comma) loses its quotes.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

std::vector<FrameResult> read_frames_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw InputError("cannot read " + path.string());
  std::map<std::string, std::size_t> col;
  const std::vector<std::string> header = split(line);
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  std::vector<std::string> needed = {"frame", "stamp", "raw_points", "points", "iterations", "converged"};
  for (const char* s : kStageNames) needed.push_back(std::string(s) + "_ms");
  for (const auto& n : needed) {
    if (!col.count(n)) throw InputError(path.string() + ": no column '" + n + "'");
  }
  std::vector<FrameResult> frames;
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> c = split(line);
    if (c.size() != header.size()) {
      throw InputError(path.string() + ":" + std::to_string(row) + ": " + std::to_string(c.size()) +
                       " cells, the header has " + std::to_string(header.size()));
    }
    try {
      FrameResult f;
      f.index = std::stoul(c[col["frame"]]);
      f.stamp = std::stod(c[col["stamp"]]);
      f.raw_points = std::stoul(c[col["raw_points"]]);
      f.points = std::stoul(c[col["points"]]);
      std::array<double, kStageNames.size()> t;
      for (std::size_t s = 0; s < kStageNames.size(); ++s)
        t[s] = std::stod(c[col[std::string(kStageNames[s]) + "_ms"]]);
      f.times = {t[0], t[1], t[2], t[3], t[4], t[5]};
      f.registration.iterations = std::stoi(c[col["iterations"]]);
      f.registration.converged = c[col["converged"]] == "1";
      frames.push_back(f);
    } catch (const std::logic_error&) {
      throw InputError(path.string() + ":" + std::to_string(row) + ": not a number in '" + line + "'");
    }
  }
  return frames;
}

std::string run_method(const RunFiles& r) {
  return r.failed ? r.summary.value("method", "") : r.summary["parameters"].value("method", "");
}

std::string run_backend(const RunFiles& r) { return r.summary.value("backend", ""); }

RunFiles read_run_files(const std::filesystem::path& dir) {
  RunFiles r;
  r.dir = dir;
  if (!std::filesystem::exists(dir / "summary.json")) {
    if (!std::filesystem::exists(dir / kFailedRunFile)) {
      throw InputError(dir.string() + ": not a run directory (no summary.json or " + kFailedRunFile + ")");
    }
    r.summary = read_json(dir / kFailedRunFile);
    r.failed = true;
    return r;
  }
  r.summary = read_json(dir / "summary.json");
  r.frames = read_frames_csv(dir / "frames.csv");
  const Trajectory poses = read_trajectory(dir / "poses_kitti.txt", TrajectoryFormat::kKitti);
  if (poses.size() != r.frames.size()) {
    throw InputError(dir.string() + ": poses_kitti.txt has " + std::to_string(poses.size()) + " poses, frames.csv " +
                     std::to_string(r.frames.size()) + " rows");
  }
  for (std::size_t i = 0; i < poses.size(); ++i) r.trajectory.push_back(r.frames[i].stamp, poses.poses[i]);
  for (const char* key : {"sequence", "backend", "parameters"}) {
    if (!r.summary.contains(key)) throw InputError((dir / "summary.json").string() + ": no '" + key + "'");
  }
  return r;
}

void write_failed_run(const std::filesystem::path& dir, const nlohmann::json& description, const std::string& error) {
  std::filesystem::create_directories(dir);
  nlohmann::json j = description;
  j["error"] = error;
  std::ofstream(dir / kFailedRunFile) << j.dump(2) << "\n";
}

}  // namespace canyon::bench
