#include "tools/backends/backend_factory.hpp"

#include <omp.h>

#include <iostream>

#include "core/types/error.hpp"
#include "cpu/cpu_backend.hpp"
#if CANYON_HAVE_CUDA
#include "cuda/cuda_backend.hpp"
#endif

namespace canyon {

bool cuda_backend_available(std::string* why_not) {
#if CANYON_HAVE_CUDA
  return cuda::device_available(why_not);
#else
  if (why_not) *why_not = "this build of canyon has no CUDA backend (configured without a CUDA compiler)";
  return false;
#endif
}

std::unique_ptr<Backend> make_backend(BackendKind kind, int threads, int device) {
  if (kind == BackendKind::kCpu) return std::make_unique<cpu::CpuBackend>(threads);
  std::string why;
  const bool gpu = cuda_backend_available(&why);
  if (kind == BackendKind::kCuda && !gpu) throw BackendError("--backend cuda: " + why);
  if (!gpu) {
    std::cerr << "canyon: notice: no usable GPU (" << why << "); using the CPU backend\n";
    return std::make_unique<cpu::CpuBackend>(threads);
  }
#if CANYON_HAVE_CUDA
  auto cuda = std::make_unique<cuda::CudaBackend>(device, 0);
  cuda->set_host_threads(threads > 0 ? threads : omp_get_max_threads());  // as the CPU backend counts them
  return cuda;
#else
  return std::make_unique<cpu::CpuBackend>(threads);
#endif
}

}  // namespace canyon
