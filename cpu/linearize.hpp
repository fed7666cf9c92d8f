#pragma once
#include "cpu/cpu_types.hpp"

namespace canyon::cpu {

// The one place the OpenMP backend maps (factor, target) to its loop: nearest neighbours in a k-d tree for
// ICP and G-ICP, neighbour voxels for VGICP and NDT. Throws BackendError for a pair no method uses.
LinearSystem6 linearize(const BackendTarget& target, const PointCloud& source, const Rigidf& T,
                        const CorrespondenceParams& params, int threads);

}  // namespace canyon::cpu
