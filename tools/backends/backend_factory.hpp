#pragma once
// The run-time choice of backend. It lives outside core/, in the umbrella `canyon` library that links every
// backend this build has, so core itself never includes cpu/ or cuda/.
#include <memory>
#include <string>

#include "core/backend/backend.hpp"
#include "core/backend/backend_names.hpp"

namespace canyon {

// kAuto picks the GPU when one is present and the CPU otherwise (with a notice on stderr).
// kCuda without a usable GPU throws BackendError. `threads` <= 0 keeps OpenMP's default; the CUDA backend
// gets them for its host-side work (CudaBackend::host_threads). `device` is the GPU's index (kCuda, and kAuto
// when it picks the GPU): one backend per device runs several GPUs in one process; an index the machine lacks
// throws BackendError saying how many it has.
std::unique_ptr<Backend> make_backend(BackendKind kind, int threads = 0, int device = 0);
bool cuda_backend_available(std::string* why_not = nullptr);

}  // namespace canyon
