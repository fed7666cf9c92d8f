canyon_test(test_math test_factors.cpp test_fast_atan2.cpp test_feature_factors.cpp test_radix_sort.cpp test_robust_kernel.cpp test_sym3_eigen.cpp)
# As the backends compile these factors (cpu/CMakeLists.txt): a fused multiply-add turns the exact zero distance of a
# point on its line into 3e-8, wherever the optimiser does not fold the call (the ASan build, say).
target_compile_options(test_math PRIVATE -ffp-contract=off)
