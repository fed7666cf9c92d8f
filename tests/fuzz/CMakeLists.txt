# libFuzzer targets for every reader (CANYON_FUZZ=ON, clang); tools/scripts/fuzz.sh builds, seeds and runs them.
add_library(canyon_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(canyon_fuzz_support PUBLIC canyon_core)

# canyon_fuzz_target(NAME SOURCE [EXTENSION]): EXTENSION names the input file for the readers that go by it.
function(canyon_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE canyon_fuzz_support)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  if(ARGC GREATER 2)
    target_compile_definitions(${name} PRIVATE CANYON_FUZZ_EXTENSION="${ARGV2}")
  endif()
endfunction()

canyon_fuzz_target(fuzz_pcd fuzz_scan.cpp .pcd)
canyon_fuzz_target(fuzz_ply fuzz_scan.cpp .ply)
canyon_fuzz_target(fuzz_kitti_bin fuzz_scan.cpp .bin)
canyon_fuzz_target(fuzz_trajectory fuzz_trajectory.cpp)
canyon_fuzz_target(fuzz_times_txt fuzz_times_txt.cpp)
canyon_fuzz_target(fuzz_config fuzz_config.cpp)
canyon_fuzz_target(fuzz_ros1_bag fuzz_recording.cpp .bag)
canyon_fuzz_target(fuzz_velodyne_pcap fuzz_recording.cpp .pcap)
