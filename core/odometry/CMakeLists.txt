target_sources(canyon_core PRIVATE
  accuracy.cpp
  deskew.cpp
  frame_step.cpp
  odometry.cpp
  params.cpp
  register_scans.cpp
  run_accuracy.cpp
  run_outputs.cpp
  run_sequence.cpp
)
