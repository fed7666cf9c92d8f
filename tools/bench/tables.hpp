#pragma once
// The report's tables, written from summary.json alone (so every number in them is there too):
//   tables.md     per sequence, accuracy (or consistency) and time per frame per stage, as the paper's
//                 Tables 6 and 5, with links to the figures
//   accuracy.csv  one row per run: RPE, APE, KITTI drift, consistency (empty cells where they do not apply)
//   timing.csv    one row per run and stage: max, min, mean, median, p99 (ms) and the count of outliers
#include <filesystem>
#include <nlohmann/json.hpp>

namespace canyon::bench {

void write_tables(const std::filesystem::path& report_dir, const nlohmann::json& summary);

}  // namespace canyon::bench
