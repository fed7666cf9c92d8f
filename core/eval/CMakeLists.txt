# Trajectory evaluation: evo's APE and RPE, the KITTI devkit's drift metric, and the benchmark paper's
# statistics and motion-difference factor.
target_sources(canyon_core PRIVATE
  alignment.cpp
  ape.cpp
  association.cpp
  camera_to_lidar.cpp
  kitti_metric.cpp
  motion_difference.cpp
  pose_pairs.cpp
  pose_relation.cpp
  rotation_angle.cpp
  rpe.cpp
  statistics.cpp
)
