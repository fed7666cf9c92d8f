# A 10,000-frame simulated drive through canyon::Odometry with the resident memory sampled (issue 15).
find_package(CLI11 REQUIRED)
add_executable(bench_soak bench_soak.cpp)
target_link_libraries(bench_soak PRIVATE canyon canyon_sim CLI11::CLI11)
if(CANYON_HAVE_CUDA)
  target_compile_definitions(bench_soak PRIVATE CANYON_HAVE_CUDA=1)
endif()
