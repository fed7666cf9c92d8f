#include "cuda/device_context.hpp"

#include <cstring>
#include <limits>

#include "cuda/check.hpp"

namespace canyon::cuda {

DeviceContext::DeviceContext(int device, std::size_t pool_limit_bytes) : device_(device), limit_(pool_limit_bytes) {
  try {
    create();
  } catch (...) {
    destroy();
    throw;
  }
}

void DeviceContext::create() {
  const int device = device_;
  CANYON_CUDA_CHECK(cudaSetDevice(device));
  cudaDeviceProp prop{};
  CANYON_CUDA_CHECK(cudaGetDeviceProperties(&prop, device));
  device_name_ = prop.name;
  multiprocessors_ = prop.multiProcessorCount;
  CANYON_CUDA_CHECK(cudaStreamCreateWithFlags(&stream_, cudaStreamNonBlocking));

  cudaMemPoolProps props{};
  props.allocType = cudaMemAllocationTypePinned;
  props.location.type = cudaMemLocationTypeDevice;
  props.location.id = device;
  CANYON_CUDA_CHECK(cudaMemPoolCreate(&pool_, &props));
  // Keep freed memory in the pool: a frame's buffers are reused by the next frame without the driver.
  uint64_t keep = std::numeric_limits<uint64_t>::max();
  CANYON_CUDA_CHECK(cudaMemPoolSetAttribute(pool_, cudaMemPoolAttrReleaseThreshold, &keep));

  CANYON_CUDA_CHECK(cudaHostAlloc(reinterpret_cast<void**>(&host_scalars_), sizeof(HostScalars), cudaHostAllocMapped));
  std::memset(host_scalars_, 0, sizeof(HostScalars));
  CANYON_CUDA_CHECK(cudaHostGetDevicePointer(reinterpret_cast<void**>(&device_scalars_), host_scalars_, 0));
  CANYON_CUDA_CHECK(cudaEventCreateWithFlags(&upload_done_, cudaEventDisableTiming));
  // Four bytes outside the cap's accounting, so that even a tiny cap leaves the backend constructible.
  CANYON_CUDA_CHECK(cudaMallocFromPoolAsync(reinterpret_cast<void**>(&reduce_ticket_), sizeof(unsigned), pool_, stream_));
  CANYON_CUDA_CHECK(cudaMemsetAsync(reduce_ticket_, 0, sizeof(unsigned), stream_));
}

DeviceContext::~DeviceContext() { destroy(); }

void DeviceContext::destroy() noexcept {
  // Nothing here may throw: errors at teardown have nowhere to go.
  cudaSetDevice(device_);
  if (!stream_) return;
  cudaStreamSynchronize(stream_);
  if (partials_) cudaFreeAsync(partials_, stream_);
  if (reduce_ticket_) cudaFreeAsync(reduce_ticket_, stream_);
  cudaStreamSynchronize(stream_);
  for (cudaEvent_t e : free_events_) cudaEventDestroy(e);
  for (const auto& s : stages_) {
    cudaEventDestroy(s.start);
    cudaEventDestroy(s.stop);
  }
  if (upload_done_) cudaEventDestroy(upload_done_);
  cudaFreeHost(upload_);
  cudaFreeHost(download_);
  cudaFreeHost(host_scalars_);
  if (pool_) cudaMemPoolDestroy(pool_);
  cudaStreamDestroy(stream_);
  stream_ = nullptr;
}

void DeviceContext::make_current() const { CANYON_CUDA_CHECK(cudaSetDevice(device_)); }

void DeviceContext::synchronize() const { CANYON_CUDA_CHECK(cudaStreamSynchronize(stream_)); }

void* DeviceContext::allocate(std::size_t bytes, const char* what) {
  if (bytes == 0) return nullptr;
  if (limit_ != 0 && in_use_ + bytes > limit_) {
    throw BackendError(std::string("cuda backend: out of device memory: ") + what + " needs " + std::to_string(bytes) +
                       " bytes, and the backend's memory pool is capped at " + std::to_string(limit_) + " bytes with " +
                       std::to_string(in_use_) + " in use");
  }
  void* p = nullptr;
  const cudaError_t err = cudaMallocFromPoolAsync(&p, bytes, pool_, stream_);
  if (err == cudaErrorMemoryAllocation) {
    cudaGetLastError();  // not sticky, but leave no trace for the next check
    throw BackendError(std::string("cuda backend: out of device memory: ") + what + " needs " + std::to_string(bytes) +
                       " bytes on " + device_name_ + " (" + std::to_string(in_use_) + " bytes already held)");
  }
  check_cuda(err, "cudaMallocFromPoolAsync", __FILE__, __LINE__);
  in_use_ += bytes;
  return p;
}

void DeviceContext::release(void* pointer, std::size_t bytes) noexcept {
  if (!pointer) return;
  cudaFreeAsync(pointer, stream_);
  in_use_ -= bytes;
}

void* DeviceContext::upload_staging(std::size_t bytes) {
  CANYON_CUDA_CHECK(cudaEventSynchronize(upload_done_));
  if (bytes > upload_bytes_) {
    CANYON_CUDA_CHECK(cudaFreeHost(upload_));
    upload_ = nullptr;
    upload_bytes_ = 0;
    CANYON_CUDA_CHECK(cudaHostAlloc(&upload_, bytes, cudaHostAllocDefault));
    upload_bytes_ = bytes;
  }
  return upload_;
}

void DeviceContext::upload_enqueued() { CANYON_CUDA_CHECK(cudaEventRecord(upload_done_, stream_)); }

void* DeviceContext::download_staging(std::size_t bytes) {
  if (bytes > download_bytes_) {
    CANYON_CUDA_CHECK(cudaFreeHost(download_));
    download_ = nullptr;
    download_bytes_ = 0;
    CANYON_CUDA_CHECK(cudaHostAlloc(&download_, bytes, cudaHostAllocDefault));
    download_bytes_ = bytes;
  }
  return download_;
}

LinearSystem6* DeviceContext::reduce_partials(std::size_t blocks) {
  if (blocks > partial_blocks_) {
    void* grown = allocate(blocks * sizeof(LinearSystem6), "the reduction's block partials");
    release(partials_, partial_blocks_ * sizeof(LinearSystem6));
    partials_ = static_cast<LinearSystem6*>(grown);
    partial_blocks_ = blocks;
  }
  return partials_;
}

cudaEvent_t DeviceContext::record_event() {
  cudaEvent_t e;
  if (free_events_.empty()) {
    CANYON_CUDA_CHECK(cudaEventCreate(&e));
  } else {
    e = free_events_.back();
    free_events_.pop_back();
  }
  CANYON_CUDA_CHECK(cudaEventRecord(e, stream_));
  return e;
}

void DeviceContext::add_stage(const char* stage, cudaEvent_t start, cudaEvent_t stop) {
  stages_.push_back({stage, start, stop});
}

std::vector<StageTime> DeviceContext::take_stage_times() {
  synchronize();
  std::vector<StageTime> out;
  out.reserve(stages_.size());
  for (const auto& s : stages_) {
    float ms = 0.0f;
    CANYON_CUDA_CHECK(cudaEventElapsedTime(&ms, s.start, s.stop));
    out.push_back({s.stage, double(ms)});
    free_events_.push_back(s.start);
    free_events_.push_back(s.stop);
  }
  stages_.clear();
  return out;
}

StageScope::StageScope(DeviceContext& ctx, const char* stage) : ctx_(ctx), stage_(stage) {
  if (ctx_.stage_timing()) start_ = ctx_.record_event();
}

StageScope::~StageScope() {
  if (!start_) return;
  // A failed stage has already thrown; its events are simply not reported.
  try {
    ctx_.add_stage(stage_, start_, ctx_.record_event());
  } catch (const BackendError&) {
  }
}

}  // namespace canyon::cuda
