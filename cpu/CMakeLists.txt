# canyon_cpu: the OpenMP backend.
add_library(canyon_cpu
  cpu_backend.cpp
  covariances.cpp
  downsample.cpp
  group_by_voxel.cpp
  isa.cpp
  linearize.cpp
  voxel_map.cpp
)
add_library(canyon::cpu ALIAS canyon_cpu)
target_link_libraries(canyon_cpu PUBLIC canyon_core OpenMP::OpenMP_CXX tsl::robin_map)
# No fused multiply-adds: the neighbour search must round distances as the CUDA backend does.
target_compile_options(canyon_cpu PRIVATE -ffp-contract=off $<$<CONFIG:Release>:-O3>)
# A second build of the NDT kernel for AVX2 CPUs, chosen at run time (cpu/isa.hpp), where GCC targets x86-64
# (its target pragma and __builtin_cpu_supports("x86-64-v3"); Clang's sanitizer builds run the baseline only).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_sources(canyon_cpu PRIVATE linearize_avx2.cpp)
  target_compile_definitions(canyon_cpu PRIVATE CANYON_CPU_AVX2_KERNELS)
endif()
install(TARGETS canyon_cpu EXPORT canyonTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canyon/cpu
        FILES_MATCHING PATTERN "*.hpp")
