# The CUDA backend's benchmark: per-stage device times, frame latency and multi-pipeline throughput, beside
# the CPU backend on the same host. The simulated drive needs the test suite's synthetic street.
if(NOT CANYON_HAVE_CUDA)
  return()
endif()
add_executable(bench_cuda bench_cuda.cpp frame_pipeline.cpp)
target_link_libraries(bench_cuda PRIVATE canyon Threads::Threads)
if(TARGET canyon_test_support)
  target_link_libraries(bench_cuda PRIVATE canyon_test_support)
  target_compile_definitions(bench_cuda PRIVATE CANYON_BENCH_SYNTHETIC_DRIVE=1)
endif()
