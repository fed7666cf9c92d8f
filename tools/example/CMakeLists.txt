# Builds in-tree with the project, or on its own against an installed canyon:
#   cmake -S tools/example -B build-example -DCMAKE_PREFIX_PATH=/path/to/prefix
if(NOT TARGET canyon)
  cmake_minimum_required(VERSION 3.24)
  project(canyon_example LANGUAGES CXX)
  find_package(canyon REQUIRED)
  set(CANYON_TARGET canyon::canyon)
else()
  set(CANYON_TARGET canyon)
endif()
add_executable(minimal_odometry minimal_odometry.cpp)
target_link_libraries(minimal_odometry PRIVATE ${CANYON_TARGET})
