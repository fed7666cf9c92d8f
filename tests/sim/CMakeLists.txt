# The simulator's tests (issue 3). Each runs in a few seconds on 2 threads.
add_library(canyon_sim_test_support STATIC sim_test_support.cpp)
target_link_libraries(canyon_sim_test_support PUBLIC canyon_sim canyon_test_support)

function(sim_test name)
  canyon_test(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE canyon_sim_test_support OpenMP::OpenMP_CXX)
endfunction()

sim_test(sim_sensor_geometry_test)
sim_test(sim_velodyne_reference_test)
sim_test(sim_determinism_test)
sim_test(sim_ground_truth_test)
sim_test(sim_factors_test)
sim_test(sim_sequence_test)
sim_test(sim_traffic_test)
sim_test(sim_registration_test)
sim_test(sim_hard_motion_test)
sim_test(sim_feature_odometry_test)
