#pragma once
// A target's parts moved into the target frame, covariances rotated with them, in part order (as the CPU
// backend's merge_parts does it).
#include <cstddef>
#include <memory>
#include <vector>

#include "core/math/rigid.hpp"
#include "cuda/device_buffer.hpp"

namespace canyon::cuda {

struct DevicePart {
  const Vec3f* points;
  const Sym3f* covariances;  // null when the merged cloud carries none
  std::size_t size;
  Rigidf T_target_part;
};

struct MergedCloud {
  DeviceBuffer<Vec3f> points;
  DeviceBuffer<Sym3f> covariances;  // empty unless every part has them
  std::size_t size = 0;
};

MergedCloud merge_parts(const std::shared_ptr<DeviceContext>& ctx, const std::vector<DevicePart>& parts,
                        bool with_covariances);

}  // namespace canyon::cuda
