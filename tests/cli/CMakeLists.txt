canyon_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE CANYON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli canyon_cli)

# The README's library example, built against an installed canyon with find_package(canyon).
add_executable(make_test_sequence make_test_sequence.cpp)
target_link_libraries(make_test_sequence PRIVATE canyon canyon_test_support)
add_test(NAME install_and_build_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/example_sequence)
add_test(NAME make_example_sequence COMMAND make_test_sequence ${CMAKE_CURRENT_BINARY_DIR}/example_sequence 4)
set_tests_properties(make_example_sequence PROPERTIES FIXTURES_SETUP example_sequence)
set_tests_properties(install_and_build_example PROPERTIES FIXTURES_REQUIRED example_sequence TIMEOUT 600)

canyon_test(test_cli_recordings test_cli_recordings.cpp)
add_dependencies(test_cli_recordings canyon_cli)

# Numeric flags out of range, one table row per case.
canyon_test(test_cli_flag_table test_cli_flag_table.cpp)
add_dependencies(test_cli_flag_table canyon_cli)
