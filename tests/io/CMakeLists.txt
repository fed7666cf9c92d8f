# I/O tests: generated files for every format and failure, plus the real scans in $CANYON_DATA.
add_library(canyon_io_test_fixtures STATIC io_fixtures.cpp)
target_link_libraries(canyon_io_test_fixtures PUBLIC canyon canyon_test_support GTest::gtest)

canyon_test(test_scan_io test_scan_round_trip.cpp test_pcd_fields.cpp test_ply_fields.cpp test_malformed_scans.cpp)
target_link_libraries(test_scan_io PRIVATE canyon_io_test_fixtures liblzf::liblzf)

# Bad input, one table row per case: scans, trajectories, and scans the odometry cannot register.
canyon_test(test_bad_input_table test_bad_input_table.cpp)
target_link_libraries(test_bad_input_table PRIVATE canyon_io_test_fixtures liblzf::liblzf)

canyon_test(test_real_scans test_real_scans.cpp)
target_link_libraries(test_real_scans PRIVATE canyon_io_test_fixtures)

canyon_test(test_sequence_io test_sequence.cpp)
target_link_libraries(test_sequence_io PRIVATE canyon_io_test_fixtures)

canyon_test(test_trajectory_io test_trajectory_io.cpp)
target_link_libraries(test_trajectory_io PRIVATE canyon_io_test_fixtures)

# ROS 1 bags: the real ones in $CANYON_DATA, and unusual layouts written at test time by Debian's python3-rosbag.
find_program(CANYON_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
canyon_test(test_ros1_bags test_ros1_bags.cpp)
target_link_libraries(test_ros1_bags PRIVATE canyon_io_test_fixtures)
target_compile_definitions(test_ros1_bags PRIVATE CANYON_DEBIAN_PYTHON="${CANYON_DEBIAN_PYTHON}"
                           CANYON_ROS1_FIXTURE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/fixtures/make_ros1_bags.py")

# Velodyne pcaps: the real captures in $CANYON_DATA against reference decodes, and captures written by the test.
canyon_test(test_velodyne_pcap test_velodyne_pcap.cpp)
target_link_libraries(test_velodyne_pcap PRIVATE canyon_io_test_fixtures)

# ROS 2 bags: the real MCAP and sqlite3 files in $CANYON_DATA, and bags written at test time byte by byte (MCAP
# chunks compressed with liblz4 and libzstd) or with libsqlite3.
canyon_test(test_ros2_bags test_ros2_bags.cpp test_mcap_files.cpp test_rosbag2_sqlite.cpp ros2_bag_fixtures.cpp)
target_link_libraries(test_ros2_bags PRIVATE canyon_io_test_fixtures canyon::lz4 canyon::zstd ZLIB::ZLIB SQLite::SQLite3)
