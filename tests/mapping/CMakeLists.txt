canyon_test(test_feature_map test_feature_map.cpp)
# The brute-force reference must round squared distances as core/mapping/feature_map.cpp does.
target_compile_options(test_feature_map PRIVATE -ffp-contract=off)
target_link_libraries(test_feature_map PRIVATE OpenMP::OpenMP_CXX)
