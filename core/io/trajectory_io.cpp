#include "core/io/trajectory_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/detail/number_text.hpp"
#include "core/io/detail/text_lines.hpp"
#include "core/math/se3.hpp"
#include "core/types/error.hpp"

namespace canyon {
namespace {

using namespace io_detail;
using Words = std::vector<std::string_view>;

[[noreturn]] void fail_line(const std::filesystem::path& file, std::size_t line, const std::string& problem) {
  throw_file_error(file, "line " + std::to_string(line) + ": " + problem);
}

std::vector<double> parse_values(const Words& words, std::size_t first, const std::filesystem::path& file,
                                 std::size_t line) {
  std::vector<double> values;
  for (std::size_t k = first; k < words.size(); ++k) {
    double v = 0.0;
    if (!parse_number(words[k], v)) fail_line(file, line, "'" + std::string(words[k]) + "' is not a number");
    if (!std::isfinite(v)) fail_line(file, line, "non-finite value '" + std::string(words[k]) + "'");
    values.push_back(v);
  }
  return values;
}

// The top 3x4 of a transform, row-major, as KITTI stores it.
Eigen::Isometry3d from_rows(const std::vector<double>& v) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = v[4 * r + c];
  }
  return pose;
}

// Calls on_line(words, line_number) for each line that is not blank or a '#' comment.
template <typename OnLine>
void for_each_data_line(const std::string& text, OnLine on_line) {
  TextLines lines(text);
  std::string_view line;
  Words words;
  while (lines.next(line)) {
    split_words(line, words);
    if (words.empty() || words[0][0] == '#') continue;
    on_line(words, lines.line_number());
  }
}

// Rotations printed with few decimals, as many tools write them, are orthonormal only to about the last
// digit. Up to 1e-6 (KITTI's own ground truth reaches 2.2e-7, ORB-SLAM2's output 8.2e-7) a rotation is
// taken as it is, as evo takes it; beyond that evo refuses the file, and canyon replaces each such rotation
// by the nearest one and says so once per file. A matrix that is no rotation (all zero, a reflection, far
// from orthonormal) is an error.
constexpr double kOrthonormalTolerance = 1e-6;
constexpr double kRotationLimit = 1e-2;

struct RotationRepairs {
  std::size_t count = 0;
  double worst = 0.0;
};

void check_rotation(Eigen::Isometry3d& pose, const std::filesystem::path& file, std::size_t line,
                    RotationRepairs& repairs) {
  const Eigen::Matrix3d R = pose.linear();
  const double deviation = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(deviation <= kRotationLimit) || !(R.determinant() > 0.0)) {
    fail_line(file, line, "the 3x3 part is not a rotation (R^T R differs from I by " + std::to_string(deviation) +
                              ", determinant " + std::to_string(R.determinant()) + ")");
  }
  if (deviation <= kOrthonormalTolerance) return;
  pose = orthonormalized(pose);
  ++repairs.count;
  repairs.worst = std::max(repairs.worst, deviation);
}

Trajectory read_kitti(const std::filesystem::path& file, const std::string& text) {
  Trajectory trajectory;
  RotationRepairs repairs;
  for_each_data_line(text, [&](const Words& words, std::size_t line) {
    if (words.size() != 12) {
      fail_line(file, line,
                "expected 12 numbers (the row-major top 3x4 of a pose), found " + std::to_string(words.size()));
    }
    Eigen::Isometry3d pose = from_rows(parse_values(words, 0, file, line));
    check_rotation(pose, file, line, repairs);
    trajectory.push_back(static_cast<double>(trajectory.size()), pose);
  });
  if (repairs.count > 0) {
    std::fprintf(stderr,
                 "canyon: warning: %s: %zu rotations are orthonormal only to %.1e (printed with few decimals?); "
                 "each was replaced by the nearest rotation\n",
                 file.string().c_str(), repairs.count, repairs.worst);
  }
  return trajectory;
}

Trajectory read_tum(const std::filesystem::path& file, const std::string& text) {
  Trajectory trajectory;
  for_each_data_line(text, [&](const Words& words, std::size_t line) {
    if (words.size() != 8) {
      fail_line(file, line, "expected 8 numbers (stamp x y z qx qy qz qw), found " + std::to_string(words.size()));
    }
    const std::vector<double> v = parse_values(words, 0, file, line);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-9) fail_line(file, line, "the quaternion has zero length");
    q.normalize();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = q.toRotationMatrix();
    pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    // Association by stamp and RPE's pairs assume time runs forward: a stamp before the previous one is a
    // broken file (concatenated runs, a clock reset), not something to evaluate silently. Equal stamps are
    // kept, as evo keeps them: the TUM benchmark's own ground truth repeats some.
    if (!trajectory.stamps.empty() && v[0] < trajectory.stamps.back()) {
      char text[160];
      std::snprintf(text, sizeof text, "stamp %.9f is before the previous pose's %.9f (time runs backwards)",
                    v[0], trajectory.stamps.back());
      fail_line(file, line, text);
    }
    trajectory.push_back(v[0], pose);
  });
  return trajectory;
}

}  // namespace

Trajectory read_trajectory(const std::filesystem::path& path, TrajectoryFormat format) {
  const std::string text = read_file_bytes(path);
  Trajectory trajectory = format == TrajectoryFormat::kKitti ? read_kitti(path, text) : read_tum(path, text);
  if (trajectory.empty()) throw_file_error(path, "no poses in the file");
  return trajectory;
}

void write_trajectory(const std::filesystem::path& path, const Trajectory& trajectory, TrajectoryFormat format) {
  if (format == TrajectoryFormat::kTum && trajectory.stamps.size() != trajectory.poses.size()) {
    throw_file_error(path, "the trajectory has " + std::to_string(trajectory.stamps.size()) + " stamps for " +
                               std::to_string(trajectory.poses.size()) + " poses");
  }
  std::string out;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    out += trajectory_line(trajectory.poses[i], format == TrajectoryFormat::kTum ? trajectory.stamps[i] : 0.0, format);
  }
  write_file_bytes(path, out);
}

std::string trajectory_line(const Eigen::Isometry3d& pose, double stamp, TrajectoryFormat format) {
  std::string out;
  if (format == TrajectoryFormat::kKitti) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        if (r + c > 0) out += ' ';
        append_number(out, pose.matrix()(r, c));
      }
    }
  } else {
    const Eigen::Quaterniond q(pose.linear());
    append_fixed(out, stamp);
    for (double v :
         {pose.translation().x(), pose.translation().y(), pose.translation().z(), q.x(), q.y(), q.z(), q.w()}) {
      out += ' ';
      append_number(out, v);
    }
  }
  out += '\n';
  return out;
}

// A full KITTI calib.txt labels every matrix ("P0:", ..., "Tr:"); evo's example holds Tr's 12 numbers alone.
Eigen::Isometry3d read_kitti_calibration(const std::filesystem::path& path) {
  const std::string text = read_file_bytes(path);
  std::optional<std::vector<double>> tr;
  std::vector<double> bare;
  for_each_data_line(text, [&](const Words& words, std::size_t line) {
    const bool labelled = words[0].back() == ':';
    if (labelled && words[0] != "Tr:") return;
    const std::vector<double> values = parse_values(words, labelled ? 1 : 0, path, line);
    if (!labelled) {
      bare.insert(bare.end(), values.begin(), values.end());
      return;
    }
    if (values.size() != 12) fail_line(path, line, "Tr: takes 12 numbers, found " + std::to_string(values.size()));
    if (tr) fail_line(path, line, "a second Tr: line");
    tr = values;
  });
  if (!tr && bare.size() != 12) {
    throw_file_error(path, "no 'Tr:' line, and not 12 bare numbers (found " + std::to_string(bare.size()) +
                               ") for a 3x4 calibration");
  }
  return from_rows(tr ? *tr : bare);
}

Eigen::Isometry3d read_transform(const std::filesystem::path& path, const std::string& what) {
  const std::string name = what + " " + path.string();
  std::ifstream in(path);
  if (!in) throw InputError(name + ": cannot open");
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  if (!in.eof()) throw InputError(name + ": not a list of numbers");
  if (v.size() != 12 && v.size() != 16) {
    throw InputError(name + ": expected 12 or 16 numbers (a 3x4 or 4x4 matrix), found " + std::to_string(v.size()));
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = v[4 * r + c];
  return orthonormalized(T);
}

}  // namespace canyon
