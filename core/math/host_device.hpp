#pragma once
// Functions marked CANYON_HD compile for the host and, under nvcc, for the device too: the CPU and the
// CUDA backends call the very same formula, so parity tests check plumbing, not two copies of the algebra.
#if defined(__CUDACC__)
#define CANYON_HD __host__ __device__ __forceinline__
#else
#define CANYON_HD inline
#endif
