#include "core/io/sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/number_text.hpp"
#include "core/io/detail/text_lines.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

namespace fs = std::filesystem;
using io_detail::throw_file_error;

[[noreturn]] void fail_sequence(const fs::path& dir, const std::string& problem) {
  throw InputError("sequence " + dir.string() + ": " + problem);
}

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::vector<fs::path> scans_in(const fs::path& dir) {
  std::vector<fs::path> scans;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return scans;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = lower_extension(entry.path());
    if (entry.is_regular_file() && (ext == ".pcd" || ext == ".ply" || ext == ".bin")) scans.push_back(entry.path());
  }
  return scans;
}

// scans/ and velodyne/ (KITTI's layout) are more specific than the directory itself, which may hold other files.
std::vector<fs::path> find_scans(const fs::path& root) {
  std::vector<fs::path> scans;
  for (const fs::path& dir : {root / "scans", root / "velodyne", root}) {
    scans = scans_in(dir);
    if (!scans.empty()) break;
  }
  if (scans.empty()) fail_sequence(root, "no scan files (.pcd, .ply or .bin) in it or under scans/ or velodyne/");
  for (const auto& s : scans) {
    if (lower_extension(s) != lower_extension(scans[0])) {
      fail_sequence(root, "scans of two formats side by side (" + scans[0].filename().string() + ", " +
                              s.filename().string() + ")");
    }
  }
  std::sort(scans.begin(), scans.end(), [](const fs::path& a, const fs::path& b) {
    return natural_less(a.filename().string(), b.filename().string());
  });
  return scans;
}

std::vector<double> read_times_txt(const fs::path& file, std::size_t scans) {
  const std::string text = io_detail::read_file_bytes(file);
  io_detail::TextLines lines(text);
  std::string_view line;
  std::vector<std::string_view> words;
  std::vector<double> stamps;
  while (lines.next_nonblank(line)) {
    io_detail::split_words(line, words);
    double t = 0.0;
    const std::string where = "line " + std::to_string(lines.line_number()) + ": ";
    if (words.size() != 1 || !io_detail::parse_number(words[0], t) || !std::isfinite(t)) {
      throw_file_error(file, where + "expected one stamp in seconds, found '" + std::string(line) + "'");
    }
    if (!stamps.empty() && t <= stamps.back()) throw_file_error(file, where + "stamp not after the previous one");
    stamps.push_back(t);
  }
  if (stamps.size() != scans) {
    throw_file_error(file, std::to_string(stamps.size()) + " stamps for " + std::to_string(scans) + " scans");
  }
  return stamps;
}

// Names of 16 or more digits are nanoseconds since the epoch (what ROS drivers write).
bool stamps_from_nanosecond_names(const std::vector<fs::path>& scans, std::vector<double>& stamps) {
  stamps.clear();
  for (const auto& s : scans) {
    const std::string stem = s.stem().string();
    uint64_t ns = 0;
    if (stem.size() < 16 || !std::all_of(stem.begin(), stem.end(), is_digit) || !io_detail::parse_number(stem, ns)) {
      return false;
    }
    stamps.push_back(static_cast<double>(ns / 1'000'000'000) + static_cast<double>(ns % 1'000'000'000) * 1e-9);
  }
  return true;
}

bool stamps_from_second_names(const std::vector<fs::path>& scans, std::vector<double>& stamps) {
  stamps.clear();
  for (const auto& s : scans) {
    const std::string stem = s.stem().string();
    double t = 0.0;
    if (stem.find('.') == std::string::npos || !io_detail::parse_number(stem, t) || !std::isfinite(t)) return false;
    stamps.push_back(t);
  }
  return true;
}

// Stamps from names define the time order, which natural order can miss (1.5 sorts before 1.10).
void order_by_stamp(Sequence& seq) {
  std::vector<std::size_t> order(seq.scans.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return seq.stamps[a] < seq.stamps[b]; });
  std::vector<fs::path> scans;
  std::vector<double> stamps;
  for (std::size_t i : order) {
    if (!stamps.empty() && seq.stamps[i] == stamps.back()) {
      fail_sequence(seq.root, "two scans share the stamp of " + seq.scans[i].filename().string());
    }
    scans.push_back(seq.scans[i]);
    stamps.push_back(seq.stamps[i]);
  }
  seq.scans = std::move(scans);
  seq.stamps = std::move(stamps);
}

void assign_stamps(Sequence& seq, double period) {
  const fs::path times = seq.root / "times.txt";
  if (fs::exists(times)) {
    seq.stamps = read_times_txt(times, seq.scans.size());
    seq.stamp_source = "times.txt";
  } else if (stamps_from_nanosecond_names(seq.scans, seq.stamps)) {
    seq.stamp_source = "file names (ns)";
    order_by_stamp(seq);
  } else if (stamps_from_second_names(seq.scans, seq.stamps)) {
    seq.stamp_source = "file names (s)";
    order_by_stamp(seq);
  } else {
    seq.stamps.resize(seq.scans.size());
    for (std::size_t i = 0; i < seq.scans.size(); ++i) seq.stamps[i] = static_cast<double>(i) * period;
    seq.stamp_source = "period";
  }
}

void load_ground_truth(Sequence& seq) {
  const fs::path kitti = seq.root / "groundtruth_kitti.txt", tum = seq.root / "groundtruth_tum.txt";
  const bool is_kitti = fs::exists(kitti);
  if (!is_kitti && !fs::exists(tum)) return;
  const fs::path& file = is_kitti ? kitti : tum;
  Trajectory gt = read_trajectory(file, is_kitti ? TrajectoryFormat::kKitti : TrajectoryFormat::kTum);
  if (gt.size() != seq.scans.size()) {
    throw_file_error(file, std::to_string(gt.size()) + " poses for " + std::to_string(seq.scans.size()) + " scans");
  }
  if (is_kitti) gt.stamps = seq.stamps;
  seq.ground_truth = std::move(gt);
}

}  // namespace

bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && is_digit(a[ie])) ++ie;
      while (je < b.size() && is_digit(b[je])) ++je;
      // Compare the runs as numbers of any length: without leading zeros, longer is larger.
      std::size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return j < b.size();
  return a < b;  // equal up to leading zeros: any fixed order will do
}

PointCloud Sequence::read(std::size_t i, ScanReadReport* report) const {
  return recording ? recording->read(i, report) : read_scan(scans.at(i), report);
}

std::string Sequence::frame_name(std::size_t i) const {
  return recording ? recording->frame_name(i) : scans.at(i).string();
}

Sequence open_sequence(const std::filesystem::path& dir, double period, const RecordingOptions& recording) {
  if (is_recording(dir)) {
    Sequence seq;
    seq.root = dir;
    seq.recording = open_recording(dir, recording);
    if (seq.recording->size() == 0) fail_sequence(dir, "the recording holds no scan");
    seq.stamps = seq.recording->stamps();
    seq.stamp_source = recording.record_stamps ? "record times" : "message stamps";
    return seq;
  }
  if (!fs::is_directory(dir)) fail_sequence(dir, "no such directory");
  if (!(period > 0.0) || !std::isfinite(period)) {
    fail_sequence(dir, "the period must be positive, got " + std::to_string(period));
  }
  Sequence seq;
  seq.root = dir;
  seq.scans = find_scans(dir);
  assign_stamps(seq, period);
  load_ground_truth(seq);
  if (fs::exists(dir / "factors.csv")) seq.factors_csv = dir / "factors.csv";
  return seq;
}

}  // namespace canyon
