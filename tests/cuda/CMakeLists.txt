# The CUDA backend's tests. test_cuda_host runs the search and sort-key logic on the host (no GPU needed);
# test_cuda_backend skips with a printed reason when no GPU is usable.
if(NOT CANYON_HAVE_CUDA)
  return()
endif()
canyon_test(test_cuda_host test_grid_search.cpp test_sort_keys.cpp)
canyon_test(test_cuda_backend
  cuda_test_support.cpp
  test_cuda_memory.cpp
  test_cuda_parity.cpp
  test_cuda_registration.cpp
  test_voxel_sort.cpp
)
# The tests evaluate core/math on the host too (the search run on the host, the brute-force referee):
# without contraction into fused multiply-adds, as both backends round.
target_compile_options(test_cuda_host PRIVATE -ffp-contract=off)
target_compile_options(test_cuda_backend PRIVATE -ffp-contract=off)
