target_sources(canyon_core PRIVATE
  deskew.cpp
  register_scans.cpp
  odometry.cpp
  params.cpp
)
