#pragma once
// Trajectories in the two formats the field's tools read. KITTI: 12 numbers a line (the top 3x4 of
// T_world_frame, row-major), no stamps. TUM: "stamp x y z qx qy qz qw" a line; '#' starts a comment.
#include <filesystem>
#include <string>

#include "core/types/trajectory.hpp"

namespace canyon {

enum class TrajectoryFormat { kKitti, kTum };

// KITTI files get stamps 0, 1, 2, ... (frame indices). Throws InputError naming the file and line.
Trajectory read_trajectory(const std::filesystem::path& path, TrajectoryFormat format);
void write_trajectory(const std::filesystem::path& path, const Trajectory& trajectory, TrajectoryFormat format);
// One line of such a file, '\n' included, for writers that add a pose at a time (KITTI ignores the stamp).
std::string trajectory_line(const Eigen::Isometry3d& pose, double stamp, TrajectoryFormat format);
// A 4x4 (16 numbers) or 3x4 (12 numbers) row-major matrix file, re-orthonormalised. Errors name `what`
// (a flag, say) and the file.
Eigen::Isometry3d read_transform(const std::filesystem::path& path, const std::string& what = "transform");
// A KITTI calib Tr (3x4, 12 numbers, optionally after "Tr:"), as a 4x4 transform.
Eigen::Isometry3d read_kitti_calibration(const std::filesystem::path& path);

}  // namespace canyon
