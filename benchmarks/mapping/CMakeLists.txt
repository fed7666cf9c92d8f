# The LOAM scan-to-map search: canyon's FeatureMap against a pcl::KdTreeFLANN rebuilt per mapping frame, on a
# simulated drive. As in registration/CMakeLists.txt, the PCL source is compiled at the baseline ISA Debian
# built PCL with and listed first, so that the linker keeps its copies of the Eigen code both sides
# instantiate; the benchmark builds without PCL too, printing only canyon's columns.
find_package(CLI11 REQUIRED)
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)  # Debian's VTK config names an MPI target nothing here provides
find_package(PCL 1.13 QUIET COMPONENTS common kdtree)
if(PCL_FOUND)
  add_executable(bench_feature_map pcl_knn.cpp bench_feature_map.cpp)
  target_link_libraries(bench_feature_map PRIVATE ${PCL_LIBRARIES})
  target_include_directories(bench_feature_map SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bench_feature_map PRIVATE CANYON_BENCH_HAVE_PCL=1)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set_source_files_properties(pcl_knn.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64")
  endif()
else()
  message(STATUS "canyon bench: PCL 1.13 not found, bench_feature_map runs without its PCL columns")
  add_executable(bench_feature_map bench_feature_map.cpp)
endif()
target_link_libraries(bench_feature_map PRIVATE canyon canyon_sim CLI11::CLI11 OpenMP::OpenMP_CXX)
