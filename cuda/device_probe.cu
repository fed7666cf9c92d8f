#include "cuda/device_probe.hpp"

#include <cuda_runtime.h>

namespace canyon::cuda {
namespace {

__global__ void probe_kernel() {}

}  // namespace

bool device_runs_kernels(int device, std::string* why_not) {
  cudaDeviceProp prop{};
  cudaError_t err = cudaGetDeviceProperties(&prop, device);
  if (err == cudaSuccess) err = cudaSetDevice(device);
  cudaFuncAttributes attributes{};
  if (err == cudaSuccess) err = cudaFuncGetAttributes(&attributes, probe_kernel);
  if (err == cudaSuccess) return true;
  cudaGetLastError();
  if (why_not) {
    *why_not = "GPU " + std::to_string(device);
    if (prop.name[0] != '\0') {
      *why_not += " (" + std::string(prop.name) + ", compute capability " + std::to_string(prop.major) + "." +
                  std::to_string(prop.minor) + ")";
    }
    *why_not += " cannot run this build's kernels: " + std::string(cudaGetErrorString(err)) +
                " (configure with CANYON_CUDA_ALL_ARCHS=ON or set CMAKE_CUDA_ARCHITECTURES)";
  }
  return false;
}

}  // namespace canyon::cuda
