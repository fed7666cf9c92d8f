#pragma once
// Shared pieces of the CUDA backend's tests: the skip when no GPU is usable, the clouds both backends are
// compared on, and the comparisons themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/types/point_cloud.hpp"
#include "cuda/cuda_backend.hpp"

#define CANYON_REQUIRE_GPU()                                                          \
  do {                                                                                \
    std::string canyon_gpu_why;                                                       \
    if (!::canyon::cuda::device_available(&canyon_gpu_why))                           \
      GTEST_SKIP() << "no usable GPU, CUDA test skipped: " << canyon_gpu_why;          \
  } while (0)

namespace canyon::test {

struct NamedScan {
  std::string name;
  PointCloud cloud;
};

// Two simulated HDL-32E sweeps of the synthetic street (the second 0.8 m further on, turned 2 degrees), and
// the real HDL-32E pair when CANYON_DATA has it.
std::vector<NamedScan> parity_scans();

// Points on a lattice, each twice: exact distance ties everywhere, for the neighbour order.
PointCloud lattice_with_duplicates();

// ||a - b||_F / ||b||_F of two symmetric 3x3 matrices (off-diagonal terms counted twice).
double relative_frobenius(const Sym3f& a, const Sym3f& b);

}  // namespace canyon::test
