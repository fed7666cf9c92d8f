#include "tools/bench/tables.hpp"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/odometry/stage_times.hpp"
#include "core/types/error.hpp"

namespace canyon::bench {
namespace {

using nlohmann::json;

// The number at a path of keys, or an empty cell where the path does not lead to a number.
std::string number(const json& j, std::initializer_list<const char*> path, const char* format) {
  const json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return "";
    at = &(*at)[key];
  }
  if (!at->is_number()) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, at->get<double>());
  return buffer;
}

std::string text(const json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

std::string markdown_row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const auto& c : cells) row += " " + (c.empty() ? std::string("-") : c) + " |";
  return row + "\n";
}

std::string markdown_header(const std::vector<std::string>& cells) {
  std::string rule = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) rule += i < 2 ? " --- |" : " ---: |";
  return markdown_row(cells) + rule + "\n";
}

std::string csv_row(const std::vector<std::string>& cells) {
  std::string row;
  for (std::size_t i = 0; i < cells.size(); ++i) row += (i ? "," : "") + cells[i];
  return row + "\n";
}

// The accuracy columns of a run, in one format for both the CSV (full precision) and the Markdown.
struct AccuracyColumns {
  const char* metres;
  const char* degrees;
  const char* drift;
};

std::vector<std::string> accuracy_cells(const json& run, const AccuracyColumns& f, bool with_delta_meters) {
  const json a = run.value("accuracy", json::object());
  std::vector<std::string> cells = {
      number(a, {"rpe_translation_m", "rmse"}, f.metres), number(a, {"rpe_translation_m", "mean"}, f.metres),
      number(a, {"rpe_rotation_deg", "rmse"}, f.degrees), number(a, {"rpe_rotation_deg", "mean"}, f.degrees)};
  if (with_delta_meters) {
    for (auto key : {std::pair{"translation_m", f.metres}, std::pair{"rotation_deg", f.degrees}}) {
      cells.push_back(number(a, {"rpe_delta_meters", key.first, "rmse"}, key.second));
      cells.push_back(number(a, {"rpe_delta_meters", key.first, "mean"}, key.second));
    }
  }
  cells.push_back(number(a, {"ape_translation_m", "rmse"}, f.metres));
  cells.push_back(number(a, {"ape_translation_m", "mean"}, f.metres));
  cells.push_back(text(a, "ape_alignment"));
  cells.push_back(number(a, {"kitti", "translation_percent"}, f.drift));
  cells.push_back(number(a, {"kitti", "rotation_deg_per_100m"}, f.drift));
  return cells;
}

std::vector<std::string> stage_cells(const json& stage, const char* format) {
  std::vector<std::string> cells;
  for (const char* key : {"max", "min", "mean", "median", "p99"}) cells.push_back(number(stage, {key}, format));
  cells.push_back(number(stage, {"outliers"}, "%.0f"));
  return cells;
}

const AccuracyColumns kCsvFormat{"%.15g", "%.15g", "%.15g"};
const AccuracyColumns kMarkdownFormat{"%.4f", "%.4f", "%.3f"};

void write_csvs(const std::filesystem::path& dir, const json& summary) {
  std::ofstream accuracy(dir / "accuracy.csv"), timing(dir / "timing.csv");
  if (!accuracy || !timing) throw InputError("cannot write the CSV tables in " + dir.string());
  accuracy
      << "sequence,method,backend,status,frames,unconverged_frames,rpe_t_rmse_m,rpe_t_mean_m,rpe_r_rmse_deg,"
         "rpe_r_mean_deg,rpe_dm_t_rmse_m,rpe_dm_t_mean_m,rpe_dm_r_rmse_deg,rpe_dm_r_mean_deg,ape_rmse_m,ape_mean_m,"
         "ape_alignment,kitti_t_percent,kitti_r_deg_per_100m,consistency_m\n";
  timing << "sequence,method,backend,stage,max_ms,min_ms,mean_ms,median_ms,p99_ms,outliers\n";
  for (const json& seq : summary["sequences"]) {
    for (const json& run : seq["runs"]) {
      std::vector<std::string> cells = {seq["label"],
                                        run["method"],
                                        run["backend"],
                                        run["status"],
                                        number(run, {"frames"}, "%.0f"),
                                        number(run, {"unconverged_frames"}, "%.0f")};
      for (auto& c : accuracy_cells(run, kCsvFormat, true)) cells.push_back(c);
      cells.push_back(number(run, {"consistency", "mean_m"}, "%.15g"));
      accuracy << csv_row(cells);
      if (!run.contains("time_ms")) continue;
      for (const char* stage : kStageNames) {
        std::vector<std::string> t = {seq["label"], run["method"], run["backend"], stage};
        for (auto& c : stage_cells(run["time_ms"][stage], "%.10g")) t.push_back(c);
        timing << csv_row(t);
      }
    }
  }
}

std::string accuracy_table(const json& seq, bool with_delta_meters, double delta_meters) {
  const bool gt = seq["ground_truth"].get<bool>();
  std::vector<std::string> header = {"method", "backend", "frames", "unconverged"};
  if (gt) {
    for (const char* h : {"RPE t RMSE [m]", "RPE t mean [m]", "RPE r RMSE [deg]", "RPE r mean [deg]"})
      header.push_back(h);
    if (with_delta_meters) {
      char d[32];
      std::snprintf(d, sizeof d, "%g m", delta_meters);
      for (const char* h : {"RPE t RMSE [m]", "RPE t mean [m]", "RPE r RMSE [deg]", "RPE r mean [deg]"})
        header.push_back(std::string(h) + " (" + d + ")");
    }
    for (const char* h : {"APE RMSE [m]", "APE mean [m]", "APE alignment", "KITTI t [%]", "KITTI r [deg/100 m]"})
      header.push_back(h);
  } else {
    header.push_back("consistency [m]");
  }
  std::string out = markdown_header(header);
  for (const json& run : seq["runs"]) {
    std::vector<std::string> cells = {run["method"], run["backend"]};
    if (run["status"] != "ok") {
      cells.push_back("failed: " + text(run, "error"));
      out += markdown_row(cells);
      continue;
    }
    cells.push_back(number(run, {"frames"}, "%.0f"));
    cells.push_back(number(run, {"unconverged_frames"}, "%.0f"));
    if (gt) {
      for (auto& c : accuracy_cells(run, kMarkdownFormat, with_delta_meters)) cells.push_back(c);
    } else {
      cells.push_back(number(run, {"consistency", "mean_m"}, "%.4f"));
    }
    out += markdown_row(cells);
  }
  return out;
}

std::string timing_table(const json& seq) {
  std::string out = markdown_header({"method", "backend", "stage", "max", "min", "mean", "median", "p99", "outliers"});
  for (const json& run : seq["runs"]) {
    if (!run.contains("time_ms")) continue;
    for (const char* stage : kStageNames) {
      std::vector<std::string> cells = {run["method"], run["backend"], stage};
      for (auto& c : stage_cells(run["time_ms"][stage], "%.2f")) cells.push_back(c);
      out += markdown_row(cells);
    }
  }
  return out;
}

std::string sequence_heading(const json& seq) {
  std::string h = "## " + seq["label"].get<std::string>() + "\n\n" + seq["path"].get<std::string>() + ": " +
                  std::to_string(seq["frames"].get<std::size_t>()) + " frames";
  if (seq["ground_truth"].get<bool>()) {
    h += ", ground truth" + number(seq, {"path_length_m"}, " over %.1f m");
    if (seq["factors_source"].is_string()) h += ", factors from " + seq["factors_source"].get<std::string>();
  } else {
    h += ", no ground truth";
  }
  return h + ".\n\n";
}

std::string figure_links(const json& summary, std::size_t sequence) {
  std::string out;
  for (const json& f : summary["figures"]) {
    if (f["sequence"].get<std::size_t>() != sequence) continue;
    out += "- " + f["kind"].get<std::string>() + ": [" + f["file"].get<std::string>() + "](" +
           f["file"].get<std::string>() + ")\n";
  }
  return out.empty() ? out : "Figures:\n\n" + out + "\n";
}

void write_markdown(const std::filesystem::path& dir, const json& summary) {
  const json& p = summary["parameters"];
  const bool with_dm = p["rpe"]["delta_meters"].is_number();
  const double dm = with_dm ? p["rpe"]["delta_meters"].get<double>() : 0.0;
  std::string md = "# canyon bench\n\ncanyon " + summary["canyon"]["version"].get<std::string>() + " (git " +
                   summary["canyon"]["git_revision"].get<std::string>() + ").\n\n";
  md += "RPE: evo's definition over consecutive frame pairs (delta 1 frame)";
  if (with_dm) md += number(p["rpe"], {"delta_meters"}, " and over pairs %g m of path apart");
  md +=
      "; translation in m, rotation in degrees. APE: translation after SE(3) Umeyama alignment (`origin`: a "
      "straight drive, aligned at the first pose). KITTI: the devkit's drift over 100-800 m segments, on drives of "
      "100 m or more. Consistency (no ground truth): the mean over frames of the median distance from scan k+1's "
      "points (0.25 m leaf) moved into scan k by the estimate to scan k's nearest point. Time: ms per frame from a "
      "monotonic clock; outliers are frames above Q3 + 1.5 IQR.\n\n";
  for (std::size_t s = 0; s < summary["sequences"].size(); ++s) {
    const json& seq = summary["sequences"][s];
    md += sequence_heading(seq) + accuracy_table(seq, with_dm, dm) + "\nTime per frame [ms]:\n\n" + timing_table(seq) +
          "\n" + figure_links(summary, s);
  }
  std::ofstream out(dir / "tables.md");
  if (!(out << md)) throw InputError("cannot write " + (dir / "tables.md").string());
}

}  // namespace

void write_tables(const std::filesystem::path& report_dir, const json& summary) {
  write_csvs(report_dir, summary);
  write_markdown(report_dir, summary);
}

}  // namespace canyon::bench
