# The benchmark suite (issue 5): its statistics and factors, and the small matrix through `canyon bench` and
# through the Snakemake workflow. Tests that need snakemake or matplotlib skip with the reason when absent.
canyon_test(test_bench_statistics bench_statistics_test.cpp consistency_test.cpp run_files_test.cpp)
target_link_libraries(test_bench_statistics PRIVATE canyon_bench)

canyon_test(test_bench_matrix bench_matrix_test.cpp matrix_fixture.cpp)
target_link_libraries(test_bench_matrix PRIVATE canyon_bench)
target_compile_definitions(test_bench_matrix PRIVATE CANYON_BENCH_WORKFLOW="${PROJECT_SOURCE_DIR}/benchmarks/workflow")
add_dependencies(test_bench_matrix canyon_cli)
