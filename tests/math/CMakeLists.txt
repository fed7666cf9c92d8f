canyon_test(test_math test_factors.cpp test_feature_factors.cpp)
