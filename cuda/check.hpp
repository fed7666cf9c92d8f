#pragma once
// Every CUDA call goes through CANYON_CUDA_CHECK, so a failure surfaces as a BackendError naming the call,
// where it was made and what the runtime said, instead of a later crash or a silent wrong result.
#include <cuda_runtime.h>

#include <string>

#include "core/types/error.hpp"

namespace canyon::cuda {

[[noreturn]] inline void throw_cuda_error(cudaError_t err, const char* call, const char* file, int line) {
  throw BackendError(std::string("cuda backend: ") + call + " failed at " + file + ":" + std::to_string(line) + ": " +
                     cudaGetErrorString(err));
}

inline void check_cuda(cudaError_t err, const char* call, const char* file, int line) {
  if (err != cudaSuccess) throw_cuda_error(err, call, file, line);
}

}  // namespace canyon::cuda

#define CANYON_CUDA_CHECK(call) ::canyon::cuda::check_cuda((call), #call, __FILE__, __LINE__)
// After a kernel launch: a bad configuration is reported by cudaGetLastError, not by the launch itself.
#define CANYON_CUDA_CHECK_LAUNCH(what) ::canyon::cuda::check_cuda(cudaGetLastError(), what, __FILE__, __LINE__)
