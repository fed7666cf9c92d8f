# canyon_sim: the urban-canyon LiDAR simulator behind `canyon simulate` (issue 3). Ray casting through
# Debian's Embree 3; cities, traffic and sweeps are generated from the seed, deterministically.
find_package(embree 3 REQUIRED)

add_library(canyon_sim
  city_layout.cpp
  ego_trajectory.cpp
  handheld_motion.cpp
  factors.cpp
  height_field.cpp
  mesh_builder.cpp
  path_neighbourhood.cpp
  preset.cpp
  ray_caster.cpp
  road_path.cpp
  route_planner.cpp
  scene.cpp
  scene_builder.cpp
  sensor_model.cpp
  sequence_writer.cpp
  simulator.cpp
  street_furniture.cpp
  sweep.cpp
  traffic.cpp
  traffic_setup.cpp
  viaduct_builder.cpp
)
target_link_libraries(canyon_sim PUBLIC canyon PRIVATE embree OpenMP::OpenMP_CXX)
