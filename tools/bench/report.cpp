#include "tools/bench/report.hpp"

#include <algorithm>
#include <fstream>
#include <tuple>

#include "core/registration/methods.hpp"
#include "core/types/error.hpp"
#include "core/version.hpp"
#include "tools/bench/consistency.hpp"
#include "tools/bench/figure_plan.hpp"
#include "tools/bench/renderer.hpp"
#include "tools/bench/tables.hpp"

namespace canyon::bench {
namespace {

using nlohmann::json;

struct SequenceRuns {
  std::filesystem::path path;
  std::string label;
  std::vector<RunFiles> runs;
};

std::size_t method_rank(const std::string& name) {
  const auto& methods = registered_methods();
  for (std::size_t i = 0; i < methods.size(); ++i) {
    if (methods[i].name == name) return i;
  }
  return methods.size();
}

bool run_order(const RunFiles& a, const RunFiles& b) {
  const auto key = [](const RunFiles& r) {
    return std::make_tuple(method_rank(run_method(r)), run_method(r), run_backend(r));
  };
  return key(a) < key(b);
}

std::vector<SequenceRuns> group_by_sequence(const std::vector<std::filesystem::path>& dirs) {
  std::vector<SequenceRuns> groups;
  for (const auto& dir : dirs) {
    RunFiles run = read_run_files(dir);
    if (!run.summary.contains("sequence")) throw InputError(dir.string() + ": the run names no sequence");
    std::filesystem::path path =
        std::filesystem::absolute(run.summary["sequence"].get<std::string>()).lexically_normal();
    if (!path.has_filename()) path = path.parent_path();
    auto it = std::find_if(groups.begin(), groups.end(), [&](const SequenceRuns& g) { return g.path == path; });
    if (it == groups.end()) {
      for (const auto& g : groups) {
        if (g.label == path.filename().string())
          throw InputError("two sequences are named '" + g.label + "': " + g.path.string() + " and " + path.string());
      }
      groups.push_back({path, path.filename().string(), {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(std::move(run));
  }
  for (auto& g : groups) std::stable_sort(g.runs.begin(), g.runs.end(), run_order);
  return groups;
}

json parameters(const EvaluationSettings& settings) {
  return {{"rpe",
           {{"delta_frames", 1},
            {"pairs", "consecutive, chosen on the estimate (evo's default)"},
            {"delta_meters", settings.delta_meters > 0 ? json(settings.delta_meters) : json()}}},
          {"ape", {{"alignment", "se3 (Umeyama); origin where the positions are collinear"}}},
          {"kitti", {{"lengths_m", {100, 200, 300, 400, 500, 600, 700, 800}}, {"step_frames", 10}}},
          {"outliers", "samples above Q3 + 1.5 IQR, percentiles interpolated linearly (numpy's default)"},
          {"motion_difference", "|log(T_k^-1 T_k+1)| in mixed m/rad, rho = V(phi)^-1 t (Eq. 33)"},
          {"consistency", {{"leaf_m", kConsistencyLeaf}, {"target", "every range-filtered point of scan k"}}}};
}

// figures/ belongs to the report: a figure an earlier report drew and this one does not must not linger.
void clear_figures(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".png") std::filesystem::remove(entry.path());
  }
}

}  // namespace

json write_report(const ReportOptions& options, const ReportProgress& progress) {
  if (options.runs.empty()) throw InputError("no run directory given");
  std::vector<SequenceRuns> groups = group_by_sequence(options.runs);
  std::filesystem::create_directories(options.output);
  const std::filesystem::path report_dir = std::filesystem::absolute(options.output);

  json summary;
  summary["canyon"] = {{"version", version()}, {"git_revision", git_revision()}};
  summary["parameters"] = parameters(options.evaluation);
  summary["sequences"] = json::array();
  std::size_t done = 0;
  for (const auto& g : groups) {
    const Sequence sequence = open_sequence(g.path);
    std::size_t frames = 0;
    for (const auto& r : g.runs) frames = std::max(frames, r.trajectory.size());
    json seq = describe_sequence(g.label, sequence, frames);
    seq["runs"] = json::array();
    for (const auto& r : g.runs) {
      seq["runs"].push_back(evaluate_run(r, report_dir, sequence, options.evaluation));
      if (progress) progress(++done, options.runs.size(), r.dir);
    }
    summary["sequences"].push_back(std::move(seq));
  }
  summary["figures"] = options.figures ? plan_figures(summary["sequences"]) : json::array();

  std::ofstream(report_dir / "summary.json") << summary.dump(1) << "\n";
  write_tables(report_dir, summary);
  clear_figures(report_dir / "figures");
  if (options.figures) render_figures(find_renderer(), report_dir);
  return summary;
}

}  // namespace canyon::bench
