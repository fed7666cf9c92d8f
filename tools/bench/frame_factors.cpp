#include "tools/bench/frame_factors.hpp"

#include <fstream>
#include <sstream>

#include "core/eval/motion_difference.hpp"
#include "core/io/scan_io.hpp"
#include "core/types/error.hpp"

namespace canyon::bench {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::filesystem::path& path) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw InputError(path.string() + ": no column '" + name + "'");
}

double share_of_moving(const PointCloud& scan) {
  if (scan.empty()) return 0.0;
  std::size_t moving = 0;
  for (uint8_t m : scan.moving) moving += m != 0 ? 1 : 0;
  return double(moving) / double(scan.size());
}

std::vector<double> first(std::vector<double> v, std::size_t n) {
  if (v.size() > n) v.resize(n);
  return v;
}

}  // namespace

FactorsTable read_factors_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw InputError(path.string() + ": cannot read the header");
  const std::vector<std::string> header = split(line);
  const std::size_t md = column(header, "motion_difference", path);
  const std::size_t ms = column(header, "moving_share", path);
  const std::size_t me = column(header, "mask_elevation_deg", path);
  FactorsTable t;
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    try {
      if (cells.size() != header.size()) throw std::invalid_argument("cell count");
      t.motion_difference.push_back(std::stod(cells.at(md)));
      t.moving_share.push_back(std::stod(cells.at(ms)));
      t.mask_elevation_deg.push_back(std::stod(cells.at(me)));
    } catch (const std::logic_error&) {
      throw InputError(path.string() + ":" + std::to_string(row) + ": expected " + std::to_string(header.size()) +
                       " numbers, got '" + line + "'");
    }
  }
  return t;
}

std::optional<std::vector<double>> moving_shares_from_scans(const Sequence& sequence, std::size_t frames) {
  const std::size_t n = std::min(frames, sequence.size());
  if (n == 0) return std::nullopt;
  std::vector<double> shares;
  for (std::size_t k = 0; k < n; ++k) {
    const PointCloud scan = sequence.read(k);
    if (!scan.has_moving()) {
      if (k == 0) return std::nullopt;
      throw InputError(sequence.frame_name(k) + ": no moving flag, unlike the sequence's first scan");
    }
    shares.push_back(share_of_moving(scan));
  }
  return shares;
}

FrameFactors frame_factors(const Sequence& sequence, const Trajectory& reference, std::size_t frames) {
  FrameFactors f;
  if (frames < 2) return f;
  const std::size_t pairs = frames - 1;
  f.motion_difference = first(eval::motion_difference(reference).factors, pairs);
  if (sequence.factors_csv) {
    FactorsTable t = read_factors_csv(*sequence.factors_csv);
    if (t.moving_share.size() < pairs) {
      throw InputError(sequence.factors_csv->string() + ": " + std::to_string(t.moving_share.size()) + " rows for " +
                       std::to_string(frames) + " frames");
    }
    f.moving_share = first(std::move(t.moving_share), pairs);
    f.mask_elevation_deg = first(std::move(t.mask_elevation_deg), pairs);
    f.source = "factors.csv";
  } else if (auto shares = moving_shares_from_scans(sequence, pairs)) {
    f.moving_share = std::move(*shares);
    f.source = "moving flags";
  }
  return f;
}

}  // namespace canyon::bench
