#pragma once
#include "cpu/cpu_types.hpp"

namespace canyon::cpu {

LinearSystem6 linearize(const CpuKdTreeTarget& target, const PointCloud& source, const Rigidf& T,
                        const CorrespondenceParams& params, int threads);
LinearSystem6 linearize(const CpuVoxelMapTarget& target, const PointCloud& source, const Rigidf& T,
                        const CorrespondenceParams& params, int threads);

}  // namespace canyon::cpu
