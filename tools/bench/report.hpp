#pragma once
// A benchmark report from run directories: REPORT/summary.json (every number behind the tables and
// figures, the parameters, canyon's version), tables.md, accuracy.csv, timing.csv and figures/*.png. What
// `canyon bench` ends with and what the workflow's last rule runs (`canyon bench report`), so the two give
// the same report.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/bench/run_evaluation.hpp"

namespace canyon::bench {

struct ReportOptions {
  std::vector<std::filesystem::path> runs;  // run directories, in any order
  std::filesystem::path output;
  EvaluationSettings evaluation;
  bool figures = true;
};

// Called as each run is evaluated: (runs done, runs in all, the run's directory).
using ReportProgress = std::function<void(std::size_t, std::size_t, const std::filesystem::path&)>;

// Runs are grouped by sequence (in order of first appearance) and ordered by the registry's method order,
// then backend. Throws InputError for unreadable runs, and when the figures cannot be drawn (after the
// tables and summary.json are written).
nlohmann::json write_report(const ReportOptions& options, const ReportProgress& progress = {});

}  // namespace canyon::bench
