add_library(canyon_test_support STATIC test_data.cpp synthetic_scene.cpp real_pair.cpp)
target_link_libraries(canyon_test_support PUBLIC canyon GTest::gtest)
