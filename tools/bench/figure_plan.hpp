#pragma once
// Which figures a report holds, decided here and recorded in summary.json, so the renderer
// (benchmarks/report/render.py) only draws what it is told, from the numbers next to it. Per sequence:
//   trajectory_top      top view of every run's trajectory (aligned to the ground truth when there is one)
//   trajectory_height   height against distance travelled
//   boxplot_error       per-frame RPE translation (or consistency) per run, Tukey whiskers, outliers marked (Fig. 7)
//   boxplot_time        per-frame total time per run, likewise
//   error_vs_time       accuracy (or consistency) against mean time per frame (Fig. 13)
//   error_vs_factors    per-frame translation error of two runs against motion difference, moving share and
//                       mask elevation (Figs. 8-9), where the sequence has ground truth and factors.csv or
//                       moving flags (the panels of the factors it has)
#include <nlohmann/json.hpp>
#include <string>

namespace canyon::bench {

// `sequences` is summary.json's "sequences" array; returns its "figures" array of
// {"file", "kind", "sequence" (index), "runs" (indices)}.
nlohmann::json plan_figures(const nlohmann::json& sequences);

// A label as a file-name part: anything but letters, digits, '.', '-' and '_' becomes '_'.
std::string file_part(const std::string& label);

}  // namespace canyon::bench
