#pragma once
// The KITTI odometry benchmark's drift metric (devkit evaluate_odometry.cpp). From every 10th frame
// f of the ground truth and for each length L in 100, 200, ..., 800 m, the segment ends at the first
// frame l whose ground-truth path length from the start exceeds dist[f] + L. Its error pose is
// E = (P_f^-1 P_l)^-1 (Q_f^-1 Q_l), with P the estimate and Q the ground truth;
// t_err = |t(E)| / L and r_err = acos(clamp((tr R(E) - 1) / 2)) / L.
// Like the devkit, path lengths, errors and their means are single precision: a segment may end one
// frame off a double computation, and rotation errors come in steps of a few 1e-4 rad (smaller ones
// read as 0).
#include <cstddef>
#include <vector>

#include "core/eval/pose_pairs.hpp"
#include "core/eval/statistics.hpp"
#include "core/types/trajectory.hpp"

namespace canyon::eval {

struct KittiSegment {
  std::size_t first_frame = 0;
  std::size_t last_frame = 0;
  float length = 0.0f;             // m
  float translation_error = 0.0f;  // m/m
  float rotation_error = 0.0f;     // rad/m
  float speed = 0.0f;              // m/s, L / (0.1 s x frames in the segment)
};

// Mean errors of the segments whose length (or speed) falls in a bin; bins with fewer than 3 segments
// are left out (saveErrorPlots).
struct KittiBin {
  float center = 0.0f;  // m for length bins (100..800), m/s for speed bins (2, 4, ..., 24, +-2 m/s)
  float translation_error = 0.0f;
  float rotation_error = 0.0f;
  std::size_t segments = 0;
};

struct KittiResult {
  std::vector<KittiSegment> segments;
  float translation_error = 0.0f;  // mean t_err, m/m; the benchmark shows x100 [%]
  float rotation_error = 0.0f;     // mean r_err, rad/m; the benchmark shows deg/m
  std::vector<KittiBin> by_length;
  std::vector<KittiBin> by_speed;
  // Per segment, in the units people quote: t_err [%] and r_err [deg/100 m], with their pairs (f, l).
  std::vector<double> translation_percent;
  std::vector<double> rotation_deg_per_100m;
  IndexPairs pairs;
  Statistics translation_statistics;
  Statistics rotation_statistics;
};

// The segments of one sequence (trajectories of equal length, frame by frame).
std::vector<KittiSegment> kitti_segments(const Trajectory& ground_truth, const Trajectory& estimate);

// Scores a set of segments. Several sequences are scored together by pooling all their segments,
// not by averaging per-sequence scores. Throws InputError when there are none.
KittiResult kitti_summary(std::vector<KittiSegment> segments);

// kitti_summary(kitti_segments(...)); throws InputError when the ground truth is shorter than 100 m.
KittiResult kitti_odometry_error(const Trajectory& ground_truth, const Trajectory& estimate);

}  // namespace canyon::eval
