# Reading recordings (bags, MCAP, pcaps): rates on one core beside rosbag_storage's raw read, and odometry from a
# bag beside the same run from PCD files.
add_executable(bench_recordings bench_recordings.cpp)
target_link_libraries(bench_recordings PRIVATE canyon canyon::rosbag)
