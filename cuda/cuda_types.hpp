#pragma once
// What the CUDA backend keeps behind the BackendCloud / BackendTarget handles. Each holds the context of
// the backend that made it, which checks that clouds are not mixed between backends.
#include <math.h>

#include <memory>

#include "core/backend/backend.hpp"
#include "cuda/device_buffer.hpp"
#include "cuda/neighbor_grid.hpp"
#include "cuda/voxel_map.hpp"

namespace canyon::cuda {

// Positions and, once estimated, covariances (or, for a raw sweep, point times): shared with a k-d tree target
// built from the cloud as it is.
struct CloudData {
  DeviceBuffer<Vec3f> points;  // room for at least `count`
  DeviceBuffer<Sym3f> covariances;
  DeviceBuffer<float> times;  // a sweep's (upload_sweep), else empty
  std::size_t count = 0;
  bool with_covariances = false;
};

class CudaCloud final : public BackendCloud {
 public:
  explicit CudaCloud(std::shared_ptr<DeviceContext> c) : ctx(std::move(c)), data(std::make_shared<CloudData>()) {}
  std::size_t size() const override { return data->count; }
  bool has_covariances() const override { return data->with_covariances; }

  std::shared_ptr<DeviceContext> ctx;
  std::shared_ptr<CloudData> data;
  float leaf = 0.0f;  // the leaf it was downsampled with (0: not downsampled); sizes its neighbour grid
  float radius = INFINITY;  // every point lies within this distance of the origin (the range filter's bound)
  // The grid of its neighbour searches, built on first use (a cache, hence mutable) and shared with a
  // scan-to-scan k-d tree target.
  mutable std::shared_ptr<const NeighborGrid> grid;
};

class CudaKdTreeTarget final : public BackendTarget {
 public:
  CudaKdTreeTarget(std::shared_ptr<DeviceContext> c, std::shared_ptr<const CloudData> d,
                   std::shared_ptr<const NeighborGrid> g)
      : ctx(std::move(c)), data(std::move(d)), grid(std::move(g)) {}
  std::size_t size() const override { return data->count; }

  std::shared_ptr<DeviceContext> ctx;
  std::shared_ptr<const CloudData> data;
  std::shared_ptr<const NeighborGrid> grid;
};

class CudaVoxelMapTarget final : public BackendTarget {
 public:
  explicit CudaVoxelMapTarget(std::shared_ptr<DeviceContext> c) : ctx(std::move(c)) {}
  // The voxel count is known on the device only; the first call waits for it.
  std::size_t size() const override;

  std::shared_ptr<DeviceContext> ctx;
  VoxelMapBuffers map;
  bool ndt = false;  // NDT statistics (inverse covariances) rather than VGICP's

 private:
  mutable std::size_t voxels_ = 0;
  mutable bool voxels_known_ = false;
};

}  // namespace canyon::cuda
