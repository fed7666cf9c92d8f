target_sources(canyon_core PRIVATE
  accuracy.cpp
  deskew.cpp
  feature_motion.cpp
  feature_odometry.cpp
  feature_variant.cpp
  frame_health.cpp
  frame_step.cpp
  odometry.cpp
  params.cpp
  point_odometry.cpp
  recovery.cpp
  register_scans.cpp
  run_accuracy.cpp
  run_outputs.cpp
  run_sequence.cpp
  scan_to_scan.cpp
)
