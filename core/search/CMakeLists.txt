target_sources(canyon_core PRIVATE kdtree.cpp)
# No fused multiply-adds: the neighbour search must round distances as the CUDA backend does.
set_source_files_properties(kdtree.cpp TARGET_DIRECTORY canyon_core PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
