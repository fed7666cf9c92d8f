add_executable(bench_real_pair bench_real_pair.cpp frame_step.cpp ../support/heap_allocations.cpp)
target_link_libraries(bench_real_pair PRIVATE canyon)

# Odometry over the 8 KITTI HDL-64E scans: per-stage times and frames per second.
add_executable(bench_kitti bench_kitti.cpp)
target_link_libraries(bench_kitti PRIVATE canyon)

# Basin of convergence on the test suite's synthetic street.
find_package(CLI11 REQUIRED)
if(TARGET canyon_test_support)
  add_executable(bench_basin bench_basin.cpp)
  target_link_libraries(bench_basin PRIVATE canyon canyon_test_support CLI11::CLI11)
  # Time per frame and per point from 10k to 1M raw points a scan.
  add_executable(bench_cost_vs_size bench_cost_vs_size.cpp frame_step.cpp)
  target_link_libraries(bench_cost_vs_size PRIVATE canyon canyon_test_support CLI11::CLI11)
else()
  message(STATUS "canyon bench: bench_basin and bench_cost_vs_size skipped (they need the tests' synthetic scene: CANYON_BUILD_TESTS=ON)")
endif()

# pcl::GeneralizedIterativeClosestPoint and pcl::NormalDistributionsTransform beside canyon's G-ICP and NDT. PCL stays in this target alone. Its one PCL
# source file is compiled at the baseline ISA Debian built PCL with, since Eigen aligns differently under
# AVX2, and is listed first so that the linker keeps its copies of the Eigen code both sides instantiate
# (baseline code is correct on AVX2-aligned data; the reverse is not).
# VTK is only an optional dependency of these components, and Debian's VTK config names an MPI target
# that nothing here provides: keep PCL from looking for it.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 QUIET COMPONENTS common registration filters kdtree search)
if(PCL_FOUND)
  add_executable(bench_pcl pcl_cloud.cpp pcl_gicp_step.cpp pcl_ndt_step.cpp bench_pcl.cpp frame_step.cpp)
  target_link_libraries(bench_pcl PRIVATE canyon ${PCL_LIBRARIES})
  target_include_directories(bench_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set_source_files_properties(pcl_cloud.cpp pcl_gicp_step.cpp pcl_ndt_step.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64")
  endif()
else()
  message(STATUS "canyon bench: PCL 1.13 not found, bench_pcl skipped (apt-get install libpcl-dev)")
endif()
