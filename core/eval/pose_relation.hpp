#pragma once
// What a pose error measures (evo's PoseRelation). For an error pose E (RPE: (Q_i^-1 Q_j)^-1 (P_i^-1 P_j),
// APE: P^-1 Q, with Q the reference and P the estimate):
//   trans_part      |t(E)|                   metres
//   rot_part        ||R(E) - I||_F            unitless
//   full            ||E - I4||_F             unitless
//   angle_deg/_rad  |log_SO3(R(E))|           degrees / radians
//   point_distance  | |dp_ref| - |dp_est| |  metres (RPE; for APE it equals trans_part)
#include <Eigen/Geometry>
#include <string>

namespace canyon::eval {

enum class PoseRelation { kTranslationPart, kRotationPart, kFull, kAngleDeg, kAngleRad, kPointDistance };

// The error of E for every relation but kPointDistance, which compares positions, not an error pose.
double relation_error(const Eigen::Isometry3d& E, PoseRelation relation);

// evo's command-line spelling ("trans_part", ...) and the unit of the error ("m", "deg", "rad", "").
std::string to_string(PoseRelation relation);
std::string unit_of(PoseRelation relation);

}  // namespace canyon::eval
