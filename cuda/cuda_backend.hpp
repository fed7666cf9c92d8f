#pragma once
// The CUDA backend: every stage runs on the GPU and its data stays there between calls; each Gauss-Newton
// iteration brings back only the 6x6 system. One stream and one memory pool per instance, so several
// instances (one per thread) share a card. Results are deterministic: sorts and fixed-order reductions,
// no float atomics.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/backend/backend.hpp"
#include "cuda/stage_time.hpp"

namespace canyon::cuda {

// False, with the reason, when there is no CUDA driver or device, or when this build has no kernels the
// device can run.
bool device_available(std::string* why_not = nullptr);

// memory_pool_limit_bytes caps the device memory the backend may hold (0: no cap but the card's);
// running out is a BackendError and leaves the backend usable.
std::unique_ptr<Backend> make_cuda_backend(int device = 0, std::size_t memory_pool_limit_bytes = 0);

class DeviceContext;

// A voxel map's contents in key order (for tests and tools).
struct VoxelMapContents {
  float resolution = 1.0f;
  std::vector<uint64_t> keys;
  std::vector<Vec3f> means;
  std::vector<Sym3f> covariances;
  std::vector<uint32_t> counts;
};

class CudaBackend final : public Backend {
 public:
  CudaBackend(int device, std::size_t memory_pool_limit_bytes);
  ~CudaBackend() override;
  std::string name() const override { return "cuda"; }
  std::string device_name() const;

  std::unique_ptr<BackendCloud> upload(const PointCloud& cloud) override;
  std::unique_ptr<BackendCloud> upload_sweep(const PointCloud& sweep) override;
  std::unique_ptr<BackendCloud> deskew(const BackendCloud& sweep, const DeskewTable& table) override;
  PointCloud download(const BackendCloud& cloud) override;
  std::unique_ptr<BackendCloud> downsample(const BackendCloud& cloud, const DownsampleParams& params) override;
  void estimate_covariances(BackendCloud& cloud, const CovarianceParams& params) override;
  std::unique_ptr<BackendTarget> build_target(const std::vector<TargetPart>& parts,
                                              const TargetParams& params) override;
  LinearSystem6 linearize(const BackendTarget& target, const BackendCloud& source, const Rigidf& T_target_source,
                          const CorrespondenceParams& params) override;

  // The exact k nearest neighbours of every point among the cloud's own points, nearest first, ties by
  // index, as KdTree::knn lists them: size() * k indices. k is at most 32 here.
  std::vector<uint32_t> knn(const BackendCloud& cloud, int k);
  VoxelMapContents download_voxel_map(const BackendTarget& target);

  // Device time per backend call, off by default: take_stage_times() waits for the device and returns the
  // calls made since the last take.
  void set_stage_timing(bool on);
  std::vector<StageTime> take_stage_times();

  // The host threads core's host-side work may use beside the device (hybrid's coarse step, the feature
  // front ends): 1 unless set.
  int host_threads() const override { return host_threads_; }
  void set_host_threads(int threads) { host_threads_ = threads > 0 ? threads : 1; }
  std::size_t device_bytes_in_use() const;

 private:
  std::shared_ptr<DeviceContext> ctx_;
  int host_threads_ = 1;
};

}  // namespace canyon::cuda
