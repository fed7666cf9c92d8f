# The CUDA backend's tests. The grid search logic runs on the host (no GPU needed); the rest skip with a
# printed reason when no GPU is usable.
if(NOT CANYON_HAVE_CUDA)
  return()
endif()
canyon_test(test_cuda_grid_search test_grid_search.cpp)
canyon_test(test_cuda_backend
  cuda_test_support.cpp
  test_cuda_memory.cpp
  test_cuda_parity.cpp
  test_cuda_registration.cpp
)
