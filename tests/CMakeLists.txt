find_package(GTest REQUIRED)
include(GoogleTest)

# The real scans live beside the repository; tests skip with a printed reason when CANYON_DATA is unset.
set(CANYON_TEST_DATA "$ENV{CANYON_DATA}")

# canyon_test(NAME SOURCES...): one GoogleTest binary, its tests registered with CTest, run on 2 OpenMP threads.
function(canyon_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE canyon canyon_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
endfunction()

add_subdirectory(support)
add_subdirectory(math)
add_subdirectory(parallel)
add_subdirectory(search)
add_subdirectory(cpu)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(registration)
add_subdirectory(odometry)
add_subdirectory(features)
add_subdirectory(mapping)
add_subdirectory(cli)
add_subdirectory(cuda)
add_subdirectory(sim)
add_subdirectory(bench)
