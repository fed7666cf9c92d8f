#pragma once
// The benchmark paper's three per-frame factors (Figs. 8-9), aligned with the per-frame errors: entry k
// belongs to the pair of frames (k, k+1), whose RPE is the error of registering scan k+1 to scan k.
//   motion difference   Eq. 33 on the reference trajectory (core/eval), or on the estimate without one
//   moving share        Eq. 34: factors.csv's row k, else the share of scan k's points flagged moving
//   mask elevation      Eq. 35: factors.csv's row k (degrees); only the simulator knows the skyline
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/sequence.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::bench {

struct FrameFactors {
  std::vector<double> motion_difference;
  std::vector<double> moving_share;        // empty when neither factors.csv nor moving flags exist
  std::vector<double> mask_elevation_deg;  // empty without factors.csv
  std::string source;                      // "factors.csv", "moving flags" or "" (motion difference only)
};

// The columns of factors.csv (frame, stamp, motion_difference, moving_share, mask_elevation_deg).
struct FactorsTable {
  std::vector<double> motion_difference, moving_share, mask_elevation_deg;
};
// Throws InputError naming the file and line when a row is malformed or a column is missing.
FactorsTable read_factors_csv(const std::filesystem::path& path);

// Eq. 34 from the scans themselves; nullopt when the first scan carries no moving flag.
std::optional<std::vector<double>> moving_shares_from_scans(const Sequence& sequence, std::size_t frames);

// The factors of the pairs (k, k+1) of the first `frames` frames, motion difference from `reference`.
FrameFactors frame_factors(const Sequence& sequence, const Trajectory& reference, std::size_t frames);

}  // namespace canyon::bench
