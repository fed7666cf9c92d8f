#pragma once
#include <string>

namespace canyon::cuda {

// Device time of one backend call, from CUDA events on the backend's stream.
struct StageTime {
  std::string stage;  // upload, download, downsample, covariances, build_target, linearize
  double milliseconds;
};

}  // namespace canyon::cuda
