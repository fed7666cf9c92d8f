#pragma once
// One thread per element, in blocks of kThreads.
#include <cstddef>
#include <cstdint>

namespace canyon::cuda {

constexpr int kThreads = 256;

inline unsigned blocks_for(std::size_t n) { return unsigned((n + kThreads - 1) / kThreads); }

}  // namespace canyon::cuda
