target_sources(canyon_core PRIVATE feature_map.cpp keyframe_map.cpp)
# No fused multiply-adds, so that the tests' brute-force search rounds every squared distance the same way.
set_source_files_properties(feature_map.cpp TARGET_DIRECTORY canyon_core PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
