# canyon_cpu: the OpenMP backend.
add_library(canyon_cpu
  cpu_backend.cpp
  covariances.cpp
  downsample.cpp
  group_by_voxel.cpp
  linearize.cpp
  voxel_map.cpp
)
add_library(canyon::cpu ALIAS canyon_cpu)
target_link_libraries(canyon_cpu PUBLIC canyon_core OpenMP::OpenMP_CXX tsl::robin_map)
# No fused multiply-adds: the neighbour search must round distances as the CUDA backend does.
target_compile_options(canyon_cpu PRIVATE -ffp-contract=off $<$<CONFIG:Release>:-O3>)
install(TARGETS canyon_cpu EXPORT canyonTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canyon/cpu
        FILES_MATCHING PATTERN "*.hpp")
