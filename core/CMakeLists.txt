# canyon_core: the point cloud, the math, the solver, the odometry pipeline, scan I/O and evaluation.
# No backend code lives here; backends implement core/backend/backend.hpp.
add_library(canyon_core
  types/point_cloud.cpp
  version.cpp
  backend/backend.cpp
  backend/backend_names.cpp
  math/se3.cpp
)
add_library(canyon::core ALIAS canyon_core)
target_include_directories(canyon_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/canyon>)
target_link_libraries(canyon_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE liblzf::liblzf tsl::robin_map)
target_compile_definitions(canyon_core PUBLIC CANYON_VERSION="${PROJECT_VERSION}")
# On version.cpp alone: the revision changes with every commit, and on the whole library it rebuilt all of it.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS CANYON_GIT_REVISION="${CANYON_GIT_REVISION}")
set_target_properties(canyon_core PROPERTIES OUTPUT_NAME canyon_core)
# The feature factors' sums round as the CPU backend's point-wise sums do (no fused multiply-adds).
set_source_files_properties(backend/backend.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Eigen aligns to the widest vector the compiler may use (32 bytes with AVX): fixed-size members would take
# another layout in a dependant built for another ISA (RegistrationResult's H and pose, among others), and heap
# blocks would come from Eigen's own aligned allocator on one side and be freed by free() on the other. 16 bytes,
# which malloc already gives on every 64-bit glibc, keep both sides the same for every ISA.
target_compile_definitions(canyon_core PUBLIC EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)

# Each concern adds its own sources.
add_subdirectory(parallel)
add_subdirectory(registration)
add_subdirectory(search)
add_subdirectory(features)
add_subdirectory(mapping)
add_subdirectory(odometry)
add_subdirectory(io)
add_subdirectory(eval)

install(TARGETS canyon_core EXPORT canyonTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canyon/core
        FILES_MATCHING PATTERN "*.hpp")
