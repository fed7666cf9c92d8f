add_library(canyon_test_support STATIC test_data.cpp)
target_link_libraries(canyon_test_support PUBLIC canyon GTest::gtest)
