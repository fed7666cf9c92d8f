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
if(CANYON_ISA_FLAGS)
  target_compile_options(canyon_core PUBLIC $<$<COMPILE_LANGUAGE:CXX>:${CANYON_ISA_FLAGS}>
                                            $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=${CANYON_ISA_FLAGS}>)
endif()

# Each concern adds its own sources.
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
