#include "core/eval/alignment.hpp"

#include <Eigen/SVD>
#include <limits>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

Eigen::Matrix3Xd positions(const Trajectory& t, std::size_t count) {
  Eigen::Matrix3Xd p(3, count);
  for (std::size_t i = 0; i < count; ++i) p.col(Eigen::Index(i)) = t.poses[i].translation();
  return p;
}

Trajectory transformed(Trajectory t, const Similarity& s, bool apply_scale, bool apply_rigid) {
  Eigen::Isometry3d rigid = Eigen::Isometry3d::Identity();
  rigid.linear() = s.rotation;
  rigid.translation() = s.translation;
  for (Eigen::Isometry3d& pose : t.poses) {
    if (apply_scale) pose.translation() *= s.scale;
    if (apply_rigid) pose = rigid * pose;
  }
  return t;
}

}  // namespace

Similarity umeyama_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, bool with_scale) {
  if (source.cols() != target.cols()) {
    throw InputError("Umeyama alignment needs as many source points (" + std::to_string(source.cols()) +
                     ") as target points (" + std::to_string(target.cols()) + ")");
  }
  if (source.cols() == 0) throw InputError("Umeyama alignment of empty point sets is undefined");
  const double n = double(source.cols());
  const Eigen::Vector3d mean_x = source.rowwise().mean();
  const Eigen::Vector3d mean_y = target.rowwise().mean();
  const Eigen::Matrix3Xd x = source.colwise() - mean_x;
  const Eigen::Matrix3Xd y = target.colwise() - mean_y;
  const double variance_x = x.squaredNorm() / n;
  const Eigen::Matrix3d covariance = y * x.transpose() / n;

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();
  const int significant = int((d.array() > std::numeric_limits<double>::epsilon()).count());
  if (significant < 2) {
    throw InputError("degenerate alignment: the positions of " + std::to_string(source.cols()) +
                     " poses span fewer than two dimensions, so Umeyama alignment is not possible");
  }
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  // A reflection would fit better; keep a proper rotation (Kabsch).
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;

  Similarity s;
  s.rotation = svd.matrixU() * S * svd.matrixV().transpose();
  s.scale = with_scale ? (d.asDiagonal() * S).trace() / variance_x : 1.0;
  s.translation = mean_y - s.scale * s.rotation * mean_x;
  return s;
}

Alignment align_trajectory(const Trajectory& estimate, const Trajectory& reference, AlignmentMode mode,
                           std::size_t n_to_align) {
  if (estimate.size() != reference.size()) {
    throw InputError("alignment needs trajectories of equal length, got an estimate of " +
                     std::to_string(estimate.size()) + " poses and a reference of " + std::to_string(reference.size()));
  }
  if (n_to_align > estimate.size()) {
    throw InputError("cannot align on the first " + std::to_string(n_to_align) + " poses of a trajectory of " +
                     std::to_string(estimate.size()));
  }
  const std::size_t count = n_to_align == 0 ? estimate.size() : n_to_align;
  Alignment a;
  switch (mode) {
    case AlignmentMode::kNone:
      a.aligned = estimate;
      return a;
    case AlignmentMode::kOrigin: {
      if (estimate.empty()) throw InputError("cannot align the origin of an empty trajectory");
      const Eigen::Isometry3d to_reference = reference.poses.front() * estimate.poses.front().inverse();
      a.transform.rotation = to_reference.linear();
      a.transform.translation = to_reference.translation();
      a.aligned = transformed(estimate, a.transform, false, true);
      return a;
    }
    case AlignmentMode::kSe3:
    case AlignmentMode::kSim3:
    case AlignmentMode::kScale: {
      const bool with_scale = mode != AlignmentMode::kSe3;
      a.transform = umeyama_alignment(positions(estimate, count), positions(reference, count), with_scale);
      if (mode == AlignmentMode::kScale) {
        a.transform.rotation.setIdentity();
        a.transform.translation.setZero();
      }
      a.aligned = transformed(estimate, a.transform, with_scale, mode != AlignmentMode::kScale);
      return a;
    }
  }
  return a;
}

std::string to_string(AlignmentMode mode) {
  switch (mode) {
    case AlignmentMode::kNone: return "none";
    case AlignmentMode::kSe3: return "se3";
    case AlignmentMode::kSim3: return "sim3";
    case AlignmentMode::kScale: return "scale";
    case AlignmentMode::kOrigin: return "origin";
  }
  return "unknown";
}

}  // namespace canyon::eval
