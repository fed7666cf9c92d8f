canyon_test(test_math test_factors.cpp)
