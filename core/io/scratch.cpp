#include "core/io/detail/scratch.hpp"

#include <stdexcept>

namespace canyon::io_detail {
namespace {

constexpr std::size_t kKeptCapacity = std::size_t{64} << 20;
constexpr int kSlots = static_cast<int>(ScratchSlot::kCount);

struct ThreadScratch {
  std::string buffers[kSlots];
  bool in_use[kSlots] = {};
};

ThreadScratch& thread_scratch() {
  thread_local ThreadScratch scratch;
  return scratch;
}

}  // namespace

ScratchLease::ScratchLease(ScratchSlot slot) {
  ThreadScratch& s = thread_scratch();
  const int i = static_cast<int>(slot);
  if (s.in_use[i]) throw std::logic_error("io scratch buffer leased twice on one thread");
  s.in_use[i] = true;
  bytes_ = &s.buffers[i];
  in_use_ = &s.in_use[i];
  bytes_->clear();
}

ScratchLease::~ScratchLease() {
  if (bytes_->capacity() > kKeptCapacity) std::string().swap(*bytes_);
  *in_use_ = false;
}

}  // namespace canyon::io_detail
