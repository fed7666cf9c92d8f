#pragma once
// What one CUDA backend instance owns on its GPU: a stream (so several backends share a card without
// waiting for each other), a memory pool with an optional cap, pinned staging for copies, mapped memory
// through which kernels hand small results (counts, the 6x6 system) to the host, and the events of the
// per-stage timing.
#include <cuda_runtime.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math/linear_system.hpp"
#include "cuda/stage_time.hpp"

namespace canyon::cuda {

// Written by kernels into mapped pinned memory; valid on the host after DeviceContext::synchronize().
struct HostScalars {
  LinearSystem6 system;
  uint32_t count;
};

class DeviceContext {
 public:
  // pool_limit_bytes == 0: no cap beyond the card's memory.
  DeviceContext(int device, std::size_t pool_limit_bytes);
  ~DeviceContext();
  DeviceContext(const DeviceContext&) = delete;
  DeviceContext& operator=(const DeviceContext&) = delete;

  int device() const { return device_; }
  const std::string& device_name() const { return device_name_; }
  int multiprocessors() const { return multiprocessors_; }
  cudaStream_t stream() const { return stream_; }
  // Every public backend call starts here, so a thread may drive backends on different GPUs.
  void make_current() const;
  void synchronize() const;

  // Stream-ordered allocation from this backend's pool. Throws BackendError naming `what` when the cap or
  // the card's memory is exhausted; the backend stays usable.
  void* allocate(std::size_t bytes, const char* what);
  void release(void* pointer, std::size_t bytes) noexcept;
  std::size_t bytes_in_use() const { return in_use_; }

  HostScalars& host_scalars() { return *host_scalars_; }
  HostScalars* device_scalars() { return device_scalars_; }

  // Pinned buffer for host-to-device copies. It is handed out again only once the copies enqueued since
  // the last call to upload_enqueued() have finished.
  void* upload_staging(std::size_t bytes);
  void upload_enqueued();
  // Pinned buffer for device-to-host copies, used synchronously.
  void* download_staging(std::size_t bytes);

  // Block partials and the ticket of the fixed-order reduction (cuda/fixed_order_reduce.cuh).
  LinearSystem6* reduce_partials(std::size_t blocks);
  unsigned* reduce_ticket() { return reduce_ticket_; }

  void set_stage_timing(bool on) { stage_timing_ = on; }
  bool stage_timing() const { return stage_timing_; }
  cudaEvent_t record_event();
  void add_stage(const char* stage, cudaEvent_t start, cudaEvent_t stop);
  // Waits for the stream, then returns and forgets the stages recorded since the last call.
  std::vector<StageTime> take_stage_times();

 private:
  void create();
  void destroy() noexcept;

  struct PendingStage {
    const char* stage;
    cudaEvent_t start, stop;
  };

  int device_;
  std::string device_name_;
  int multiprocessors_ = 0;
  cudaStream_t stream_ = nullptr;
  cudaMemPool_t pool_ = nullptr;
  std::size_t limit_;
  std::size_t in_use_ = 0;

  HostScalars* host_scalars_ = nullptr;
  HostScalars* device_scalars_ = nullptr;
  void* upload_ = nullptr;
  std::size_t upload_bytes_ = 0;
  cudaEvent_t upload_done_ = nullptr;
  void* download_ = nullptr;
  std::size_t download_bytes_ = 0;

  LinearSystem6* partials_ = nullptr;
  std::size_t partial_blocks_ = 0;
  unsigned* reduce_ticket_ = nullptr;

  bool stage_timing_ = false;
  std::vector<cudaEvent_t> free_events_;
  std::vector<PendingStage> stages_;
};

// Brackets one backend call with events when stage timing is on; costs nothing otherwise.
class StageScope {
 public:
  StageScope(DeviceContext& ctx, const char* stage);
  ~StageScope();
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  DeviceContext& ctx_;
  const char* stage_;
  cudaEvent_t start_ = nullptr;
};

}  // namespace canyon::cuda
