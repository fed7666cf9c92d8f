#include "tools/sim/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "core/math/se3.hpp"
#include "core/types/error.hpp"
#include "tools/sim/counter_rng.hpp"

namespace canyon::sim {
namespace {

constexpr int kMaxLasers = 64;
constexpr double kNoiseTruncation = 3.0;  // sigmas: the data-sheet accuracy is a bound, not a tail
constexpr double kIntensityNoise = 0.05;  // relative, shot noise of the return energy

// The rigid velocity taking `a` to `b` in `dt`: linear velocity of the origin and angular velocity, both
// in the world frame.
void velocity_between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double dt, Eigen::Vector3d& v,
                      Eigen::Vector3d& w) {
  v = (b.translation() - a.translation()) / dt;
  w = so3_log(b.linear() * a.linear().transpose()) / dt;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

}  // namespace

SweepSimulator::SweepSimulator(const SensorModel& sensor, const RayCaster& caster, const EgoTrajectory& ego,
                               const Traffic* traffic, uint64_t seed, bool distortion)
    : sensor_(sensor),
      caster_(caster),
      ego_(ego),
      traffic_(traffic),
      seed_(seed),
      distortion_(distortion),
      sequences_(sensor.sequences_per_sweep()) {
  const int lasers = int(sensor.lasers.size());
  if (lasers == 0 || lasers > kMaxLasers) {
    throw InputError("sensor " + sensor.name + ": " + std::to_string(lasers) + " lasers (1 to 64 supported)");
  }
  directions_.resize(std::size_t(sequences_) * lasers);
  samples_.resize(directions_.size());
  for (int q = 0; q < sequences_; ++q) {
    for (int l = 0; l < lasers; ++l) {
      const double azimuth = sensor.azimuth_at(sensor.firing_time(q, l));
      const double elevation = sensor.lasers[l].elevation_deg * M_PI / 180.0;
      directions_[std::size_t(q) * lasers + l] = beam_direction(elevation, azimuth).cast<float>();
    }
  }
}

SweepSimulator::MovingCandidates SweepSimulator::moving_candidates(const Eigen::Isometry3d& first,
                                                                   const Eigen::Isometry3d& last, double stamp) const {
  MovingCandidates out;
  if (!traffic_) return out;
  const double end = distortion_ ? stamp + sequences_ * sensor_.sequence_period_s : stamp;
  const Eigen::Vector3d a = first.translation(), b = last.translation();
  const double travel = (b - a).norm();
  const double turn = rotation_angle(first.inverse() * last);
  for (std::size_t k = 0; k < traffic_->size(); ++k) {
    const Agent& agent = traffic_->agent(k);
    if (agent.ego || agent.body.parts.empty()) continue;
    const Eigen::Vector3d p0 = traffic_->pose(k, stamp).translation();
    const Eigen::Vector3d p1 = traffic_->pose(k, end).translation();
    // The chord's midpoint and half its length, plus room for the arc of a turn.
    const Eigen::Vector3d centre = 0.5 * (p0 + p1);
    const double radius = agent.body.bounding_radius + 0.5 * (p1 - p0).norm() + 0.1;
    if (distance_to_segment(centre, a, b) - radius >= sensor_.max_range_m) continue;
    const uint32_t index = uint32_t(out.bodies.size());
    out.bodies.push_back({k, centre, radius});
    // The azimuths (as the sensor counts them at the sweep start) the sphere spans from anywhere the
    // sensor is during the sweep, widened by the sensor's turn and the lasers' spread in a sequence.
    const Eigen::Vector3d local = first.inverse() * centre;
    const double horizontal = std::hypot(local.x(), local.y());
    double half_width = M_PI;
    if (horizontal - travel > radius + travel)
      half_width = std::asin((radius + travel) / (horizontal - travel)) + turn + 0.01;
    const double middle = std::atan2(-local.y(), local.x()) * 180.0 / M_PI;
    const int lo = int(std::floor(middle - half_width * 180.0 / M_PI)),
              hi = int(std::floor(middle + half_width * 180.0 / M_PI));
    for (int degree = lo; degree <= std::min(hi, lo + 359); ++degree)
      out.by_azimuth[((degree % 360) + 360) % 360].push_back(index);
  }
  return out;
}

PlacedBody SweepSimulator::place(const Candidate& c, double t) const {
  const Agent& agent = traffic_->agent(c.agent);
  const Eigen::Isometry3d T0 = traffic_->pose(c.agent, t);
  PlacedBody body;
  body.shape = &agent.body;
  body.rotation = T0.linear().cast<float>();
  body.position = T0.translation().cast<float>();
  if (distortion_) {
    Eigen::Vector3d v, w;
    velocity_between(T0, traffic_->pose(c.agent, t + sensor_.sequence_period_s), sensor_.sequence_period_s, v, w);
    body.velocity = v.cast<float>();
    body.angular_velocity = w.cast<float>();
  }
  return body;
}

void SweepSimulator::fire_sequence(int q, uint64_t frame, double stamp, const Eigen::Isometry3d& pose,
                                   const Eigen::Isometry3d& next_pose, const MovingCandidates& candidates) {
  const int lasers = int(sensor_.lasers.size());
  const double period = sensor_.sequence_period_s;
  const double t_sequence = distortion_ ? stamp + q * period : stamp;
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  if (distortion_) velocity_between(pose, next_pose, period, v, w);
  const Eigen::Matrix3d R = pose.linear();
  const Eigen::Vector3d o = pose.translation();

  // Bodies near this sequence's vertical fan of beams, placed at the sequence's time.
  const double azimuth = sensor_.azimuth_at(q * period);
  const Eigen::Vector3d fan_normal = R * Eigen::Vector3d(std::sin(azimuth), std::cos(azimuth), 0.0);
  const Eigen::Vector3d fan_forward = R * Eigen::Vector3d(std::cos(azimuth), -std::sin(azimuth), 0.0);
  std::vector<PlacedBody> placed;
  const int degree = int(azimuth * 180.0 / M_PI) % 360;
  for (const uint32_t index : candidates.by_azimuth[degree]) {
    const Candidate& c = candidates.bodies[index];
    const Eigen::Vector3d rel = c.centre - o;
    // 0.01 rad covers the spread of the lasers' azimuths within one sequence (< 0.2 degrees).
    const double margin = c.radius + 0.01 * rel.norm() + v.norm() * period + 0.1;
    if (std::abs(rel.dot(fan_normal)) < margin && rel.dot(fan_forward) > -margin)
      placed.push_back(place(c, t_sequence));
  }

  WorldRay rays[kMaxLasers];
  SurfaceHit hits[kMaxLasers];
  for (int l = 0; l < lasers; ++l) {
    const double tau = distortion_ ? sensor_.lasers[l].firing_offset_s : 0.0;
    const Eigen::Vector3d d0 = R * directions_[std::size_t(q) * lasers + l].cast<double>();
    rays[l].origin = (o + tau * v).cast<float>();
    rays[l].direction = (d0 + tau * w.cross(d0)).normalized().cast<float>();
    rays[l].max_range = float(sensor_.max_range_m);
  }
  for (int first = 0; first < lasers; first += RayCaster::kPacket) {
    caster_.cast_static(rays + first, std::min(RayCaster::kPacket, lasers - first), hits + first);
  }
  for (const PlacedBody& body : placed) {
    for (int l = 0; l < lasers; ++l) {
      const float tau = distortion_ ? float(sensor_.lasers[l].firing_offset_s) : 0.0f;
      intersect_body(body, rays[l], tau, hits[l]);
    }
  }

  for (int l = 0; l < lasers; ++l) {
    Sample& out = samples_[std::size_t(q) * lasers + l];
    out.valid = false;
    const SurfaceHit& hit = hits[l];
    if (!hit.hit) continue;  // sky, or nothing within range
    // Rough surfaces send far more light back at grazing incidence than Lambert's cosine says: whether a
    // return is detected goes with the fourth root of the cosine, the intensity reported with the cosine.
    const double cosine = std::abs(hit.normal.dot(rays[l].direction));
    if (hit.range > sensor_.detection_range(hit.reflectivity * std::sqrt(std::sqrt(cosine)))) continue;
    const uint64_t key = hash_key({seed_, 0x5e1509, frame, uint64_t(q), uint64_t(l)});
    const auto [draw, shot_noise] = standard_normal_pair(key);
    const double noise = std::abs(draw) <= kNoiseTruncation ? draw : truncated_normal(mix64(key), kNoiseTruncation);
    const double range = hit.range + sensor_.range_noise_sigma_m * noise;
    if (range < sensor_.min_range_m || range > sensor_.max_range_m) continue;
    const Eigen::Vector3f p = float(range) * directions_[std::size_t(q) * lasers + l];
    const double energy = 255.0 * hit.reflectivity * cosine * (1.0 + kIntensityNoise * shot_noise);
    out.point = {p.x(), p.y(), p.z()};
    out.intensity = float(std::clamp(std::round(energy), 0.0, 255.0));
    out.label = uint8_t(hit.label);
    out.moving = hit.moving ? 1 : 0;
    out.valid = true;
  }
}

PointCloud SweepSimulator::simulate(uint64_t frame, double stamp, const std::function<void()>& alongside) {
  const double period = sensor_.sequence_period_s;
  const Eigen::Isometry3d start = ego_.pose(stamp);
  // The sensor's pose at the start of sequence q (frozen at the sweep's start without distortion).
  const auto pose_at = [&](int q) { return distortion_ ? ego_.pose(stamp + q * period) : start; };
  const MovingCandidates candidates = moving_candidates(start, pose_at(sequences_), stamp);
  std::exception_ptr failure;
#pragma omp parallel
  {
    // One thread runs the side job first, then joins the others on the remaining firing sequences.
    if (alongside) {
#pragma omp single nowait
      {
        try {
          alongside();
        } catch (...) {
          failure = std::current_exception();
        }
      }
    }
#pragma omp for schedule(dynamic, 32)
    for (int q = 0; q < sequences_; ++q) fire_sequence(q, frame, stamp, pose_at(q), pose_at(q + 1), candidates);
  }
  if (failure) std::rethrow_exception(failure);

  const int lasers = int(sensor_.lasers.size());
  std::size_t count = 0;
  for (const Sample& s : samples_) count += s.valid ? 1 : 0;
  PointCloud cloud;
  cloud.points.reserve(count);
  cloud.intensity.reserve(count);
  cloud.ring.reserve(count);
  cloud.time.reserve(count);
  cloud.label.reserve(count);
  cloud.moving.reserve(count);
  for (int q = 0; q < sequences_; ++q) {
    for (int l = 0; l < lasers; ++l) {
      const Sample& s = samples_[std::size_t(q) * lasers + l];
      if (!s.valid) continue;
      cloud.points.push_back(s.point);
      cloud.intensity.push_back(s.intensity);
      cloud.ring.push_back(sensor_.lasers[l].ring);
      cloud.time.push_back(float(sensor_.firing_time(q, l)));
      cloud.label.push_back(s.label);
      cloud.moving.push_back(s.moving);
    }
  }
  return cloud;
}

}  // namespace canyon::sim
