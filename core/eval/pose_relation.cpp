#include "core/eval/pose_relation.hpp"

#include <cmath>

#include "core/eval/rotation_angle.hpp"
#include "core/types/error.hpp"

namespace canyon::eval {

double relation_error(const Eigen::Isometry3d& E, PoseRelation relation) {
  switch (relation) {
    case PoseRelation::kTranslationPart:
      return E.translation().norm();
    case PoseRelation::kRotationPart:
      return (E.linear() - Eigen::Matrix3d::Identity()).norm();
    case PoseRelation::kFull:
      // The homogeneous 4x4 form, whose bottom row matches the identity's.
      return std::sqrt((E.linear() - Eigen::Matrix3d::Identity()).squaredNorm() + E.translation().squaredNorm());
    case PoseRelation::kAngleRad:
      return rotation_angle_of(E.linear());
    case PoseRelation::kAngleDeg:
      return rotation_angle_of(E.linear()) * (180.0 / M_PI);
    case PoseRelation::kPointDistance:
      break;
  }
  throw InputError("point_distance compares positions and has no error-pose form");
}

std::string to_string(PoseRelation relation) {
  switch (relation) {
    case PoseRelation::kTranslationPart: return "trans_part";
    case PoseRelation::kRotationPart: return "rot_part";
    case PoseRelation::kFull: return "full";
    case PoseRelation::kAngleDeg: return "angle_deg";
    case PoseRelation::kAngleRad: return "angle_rad";
    case PoseRelation::kPointDistance: return "point_distance";
  }
  return "unknown";
}

std::string unit_of(PoseRelation relation) {
  switch (relation) {
    case PoseRelation::kTranslationPart:
    case PoseRelation::kPointDistance: return "m";
    case PoseRelation::kAngleDeg: return "deg";
    case PoseRelation::kAngleRad: return "rad";
    case PoseRelation::kRotationPart:
    case PoseRelation::kFull: return "";
  }
  return "";
}

}  // namespace canyon::eval
