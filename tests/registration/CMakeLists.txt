canyon_test(test_synthetic_registration test_synthetic_registration.cpp)
canyon_test(test_real_pair test_real_pair.cpp)

# canyon's NDT against PCL's own (libpcl-dev, installed by install_deps.sh --bench). The PCL side is compiled
# at the baseline ISA Debian built PCL with (see benchmarks/registration/CMakeLists.txt for why).
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 QUIET COMPONENTS common registration filters kdtree search)
if(PCL_FOUND)
  canyon_test(test_ndt_against_pcl pcl_ndt_reference.cpp test_ndt_against_pcl.cpp)
  target_link_libraries(test_ndt_against_pcl PRIVATE ${PCL_LIBRARIES})
  target_include_directories(test_ndt_against_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set_source_files_properties(pcl_ndt_reference.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64")
  endif()
else()
  canyon_test(test_ndt_against_pcl test_ndt_against_pcl_absent.cpp)
endif()
canyon_test(test_feature_solver test_feature_solver.cpp)
canyon_test(test_solution_remapping test_solution_remapping.cpp)
