# Per-stage times of loam, aloam and floam on the real pair and a simulated drive, beside G-ICP.
add_executable(bench_feature_odometry bench_feature_odometry.cpp)
target_link_libraries(bench_feature_odometry PRIVATE canyon)
