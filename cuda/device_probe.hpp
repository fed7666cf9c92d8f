#pragma once
#include <string>

namespace canyon::cuda {

// True when `device` can run this build's kernels (the build targets one list of architectures).
bool device_runs_kernels(int device, std::string* why_not);

}  // namespace canyon::cuda
