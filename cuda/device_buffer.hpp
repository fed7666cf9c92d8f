#pragma once
// An array in device memory, taken from the backend's pool and given back in stream order. It holds the
// context alive, so clouds and targets may outlive the backend object that made them.
#include <cstddef>
#include <memory>
#include <utility>

#include "cuda/device_context.hpp"

namespace canyon::cuda {

template <typename T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  DeviceBuffer(std::shared_ptr<DeviceContext> ctx, std::size_t count, const char* what)
      : ctx_(std::move(ctx)), count_(count) {
    data_ = static_cast<T*>(ctx_->allocate(count * sizeof(T), what));
  }
  ~DeviceBuffer() { reset(); }
  DeviceBuffer(DeviceBuffer&& o) noexcept : ctx_(std::move(o.ctx_)), data_(o.data_), count_(o.count_) {
    o.data_ = nullptr;
    o.count_ = 0;
  }
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
    if (this != &o) {
      reset();
      ctx_ = std::move(o.ctx_);
      data_ = o.data_;
      count_ = o.count_;
      o.data_ = nullptr;
      o.count_ = 0;
    }
    return *this;
  }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;

  T* data() const { return data_; }
  std::size_t size() const { return count_; }
  std::size_t bytes() const { return count_ * sizeof(T); }

  void reset() noexcept {
    if (ctx_) ctx_->release(data_, bytes());
    data_ = nullptr;
    count_ = 0;
  }

 private:
  std::shared_ptr<DeviceContext> ctx_;
  T* data_ = nullptr;
  std::size_t count_ = 0;
};

}  // namespace canyon::cuda
