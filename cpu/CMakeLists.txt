# canyon_cpu: the OpenMP backend.
add_library(canyon_cpu
  cpu_backend.cpp
)
add_library(canyon::cpu ALIAS canyon_cpu)
target_link_libraries(canyon_cpu PUBLIC canyon_core OpenMP::OpenMP_CXX PRIVATE tsl::robin_map)
target_compile_options(canyon_cpu PRIVATE $<$<CONFIG:Release>:-O3>)
install(TARGETS canyon_cpu EXPORT canyonTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canyon/cpu
        FILES_MATCHING PATTERN "*.hpp")
