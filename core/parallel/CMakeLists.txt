# OpenMP for core's host-side tasks (core/parallel/host_tasks.hpp); the k-d tree's parts use it too.
target_sources(canyon_core PRIVATE host_tasks.cpp)
set_source_files_properties(host_tasks.cpp TARGET_DIRECTORY canyon_core PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(canyon_core PRIVATE "$<LINK_ONLY:OpenMP::OpenMP_CXX>")
