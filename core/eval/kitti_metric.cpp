#include "core/eval/kitti_metric.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

constexpr float kLengths[] = {100, 200, 300, 400, 500, 600, 700, 800};
constexpr std::size_t kStepSize = 10;  // every second at 10 Hz

// The devkit's cumulative path length, summed in float.
std::vector<float> trajectory_distances(const Trajectory& t) {
  std::vector<float> dist{0.0f};
  for (std::size_t i = 1; i < t.size(); ++i) {
    const Eigen::Vector3d d = t.poses[i - 1].translation() - t.poses[i].translation();
    const float dx = float(d.x()), dy = float(d.y()), dz = float(d.z());
    dist.push_back(dist[i - 1] + std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return dist;
}

// The devkit inverts with a general (Gauss-Jordan) inverse, not a transpose.
Eigen::Matrix4d relative(const Trajectory& t, std::size_t from, std::size_t to) {
  return t.poses[from].matrix().inverse() * t.poses[to].matrix();
}

float rotation_error(const Eigen::Matrix4d& E) {
  const float a = float(E(0, 0)), b = float(E(1, 1)), c = float(E(2, 2));
  const float d = float(0.5 * (a + b + c - 1.0));
  return std::acos(std::max(std::min(d, 1.0f), -1.0f));
}

float translation_error(const Eigen::Matrix4d& E) {
  const float dx = float(E(0, 3)), dy = float(E(1, 3)), dz = float(E(2, 3));
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

template <typename Member>
std::vector<KittiBin> bins(const std::vector<KittiSegment>& segments, const std::vector<float>& centers, float half_width,
                           Member member) {
  std::vector<KittiBin> out;
  for (float center : centers) {
    KittiBin bin;
    bin.center = center;
    float t_err = 0.0f, r_err = 0.0f;
    for (const KittiSegment& s : segments) {
      if (std::fabs(s.*member - center) < half_width) {
        t_err += s.translation_error;
        r_err += s.rotation_error;
        ++bin.segments;
      }
    }
    if (bin.segments < 3) continue;
    bin.translation_error = t_err / float(bin.segments);
    bin.rotation_error = r_err / float(bin.segments);
    out.push_back(bin);
  }
  return out;
}

}  // namespace

std::vector<KittiSegment> kitti_segments(const Trajectory& ground_truth, const Trajectory& estimate) {
  if (ground_truth.size() != estimate.size()) {
    throw InputError("the KITTI metric compares frame by frame, but the ground truth has " +
                     std::to_string(ground_truth.size()) + " poses and the estimate " + std::to_string(estimate.size()));
  }
  const std::vector<float> dist = trajectory_distances(ground_truth);
  std::vector<KittiSegment> segments;
  for (std::size_t first = 0; first < ground_truth.size(); first += kStepSize) {
    for (float length : kLengths) {
      const auto last_it =
          std::find_if(dist.begin() + std::ptrdiff_t(first), dist.end(), [&](float d) { return d > dist[first] + length; });
      if (last_it == dist.end()) continue;
      const std::size_t last = std::size_t(last_it - dist.begin());
      const Eigen::Matrix4d E = relative(estimate, first, last).inverse() * relative(ground_truth, first, last);
      KittiSegment s;
      s.first_frame = first;
      s.last_frame = last;
      s.length = length;
      s.rotation_error = rotation_error(E) / length;
      s.translation_error = translation_error(E) / length;
      s.speed = float(length / (0.1 * float(last - first + 1)));
      segments.push_back(s);
    }
  }
  return segments;
}

KittiResult kitti_summary(std::vector<KittiSegment> segments) {
  if (segments.empty()) {
    throw InputError("the KITTI metric found no segment: the ground truth path is shorter than 100 m");
  }
  KittiResult r;
  float t_err = 0.0f, r_err = 0.0f;
  for (const KittiSegment& s : segments) {
    t_err += s.translation_error;
    r_err += s.rotation_error;
    r.translation_percent.push_back(double(s.translation_error) * 100.0);
    r.rotation_deg_per_100m.push_back(double(s.rotation_error) * (180.0 / M_PI) * 100.0);
    r.pairs.emplace_back(s.first_frame, s.last_frame);
  }
  r.translation_error = t_err / float(segments.size());
  r.rotation_error = r_err / float(segments.size());
  r.by_length = bins(segments, std::vector<float>(std::begin(kLengths), std::end(kLengths)), 1.0f, &KittiSegment::length);
  std::vector<float> speeds;
  for (float speed = 2; speed < 25; speed += 2) speeds.push_back(speed);
  r.by_speed = bins(segments, speeds, 2.0f, &KittiSegment::speed);
  r.translation_statistics = compute_statistics(r.translation_percent);
  r.rotation_statistics = compute_statistics(r.rotation_deg_per_100m);
  r.segments = std::move(segments);
  return r;
}

KittiResult kitti_odometry_error(const Trajectory& ground_truth, const Trajectory& estimate) {
  return kitti_summary(kitti_segments(ground_truth, estimate));
}

}  // namespace canyon::eval
