canyon_test(eval_tests
  alignment_test.cpp
  association_test.cpp
  camera_to_lidar_test.cpp
  evo_reference_test.cpp
  kitti_metric_test.cpp
  motion_difference_test.cpp
  pose_error_test.cpp
  pose_pairs_test.cpp
  statistics_test.cpp
)
canyon_test(eval_cli_tests eval_cli_test.cpp)
