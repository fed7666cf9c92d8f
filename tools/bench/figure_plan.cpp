#include "tools/bench/figure_plan.hpp"

#include <cctype>

namespace canyon::bench {
namespace {

using nlohmann::json;

bool has_boxplot(const json& run, const char* name) {
  return run.contains("boxplots") && run["boxplots"].contains(name);
}

// Motion difference alone comes from any ground truth; the figure needs a factor the sequence itself records.
bool has_factors(const json& sequence) {
  return sequence.contains("factors") && sequence["factors_source"].is_string();
}

}  // namespace

std::string file_part(const std::string& label) {
  std::string out = label;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return out;
}

json plan_figures(const json& sequences) {
  json figures = json::array();
  for (std::size_t s = 0; s < sequences.size(); ++s) {
    const json& seq = sequences[s];
    const char* error_box = seq["ground_truth"].get<bool>() ? "rpe_translation_m" : "consistency_m";
    std::vector<std::size_t> ok, scored;
    for (std::size_t r = 0; r < seq["runs"].size(); ++r) {
      const json& run = seq["runs"][r];
      if (run["status"] != "ok") continue;
      ok.push_back(r);
      if (has_boxplot(run, error_box)) scored.push_back(r);
    }
    if (ok.empty()) continue;
    const std::string name = file_part(seq["label"].get<std::string>());
    auto add = [&](const std::string& kind, const std::vector<std::size_t>& runs) {
      figures.push_back(
          {{"file", "figures/" + kind + "_" + name + ".png"}, {"kind", kind}, {"sequence", s}, {"runs", runs}});
    };
    add("trajectory_top", ok);
    add("trajectory_height", ok);
    add("boxplot_time", ok);
    if (scored.empty()) continue;
    add("boxplot_error", scored);
    add("error_vs_time", scored);
    if (has_factors(seq))
      add("error_vs_factors", {scored.begin(), scored.begin() + std::min<std::size_t>(2, scored.size())});
  }
  return figures;
}

}  // namespace canyon::bench
