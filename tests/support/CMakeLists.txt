add_library(canyon_test_support STATIC test_data.cpp synthetic_scene.cpp synthetic_sequence.cpp real_pair.cpp)
target_link_libraries(canyon_test_support PUBLIC canyon GTest::gtest)
# Where the canyon program is, for the tests that run it (CANYON_BIN_DIR overrides).
target_compile_definitions(canyon_test_support PRIVATE CANYON_DEFAULT_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
