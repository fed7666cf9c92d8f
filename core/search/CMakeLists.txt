target_sources(canyon_core PRIVATE kdtree.cpp)
# No fused multiply-adds: the neighbour search must round distances as the CUDA backend does. OpenMP builds the
# parts of a large cloud's tree side by side; only this file of core uses it.
set_source_files_properties(kdtree.cpp TARGET_DIRECTORY canyon_core PROPERTIES
                            COMPILE_OPTIONS "-ffp-contract=off;${OpenMP_CXX_FLAGS}")
target_link_libraries(canyon_core PRIVATE "$<LINK_ONLY:OpenMP::OpenMP_CXX>")
