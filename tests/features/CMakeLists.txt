canyon_test(test_feature_extraction test_scan_lines.cpp test_feature_extraction.cpp test_real_features.cpp
            test_feature_threads.cpp test_scan_matcher.cpp test_leaf_grid.cpp
            test_ring_index.cpp test_ring_of_tangent.cpp)
canyon_test(test_range_image test_range_image.cpp test_lego_features.cpp test_lego_real.cpp)
