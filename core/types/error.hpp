#pragma once
// canyon reports failures as exceptions whose message names the input and the problem; the CLI prints
// the message and exits non-zero.
#include <stdexcept>
#include <string>

namespace canyon {

// A file, a scan or a parameter that cannot be used as given.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A backend that is absent or cannot do the work (no GPU, out of device memory, a failed CUDA call).
class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace canyon
