#pragma once
// Per-thread byte buffers that keep their memory from one frame to the next. A frame's transient buffers would
// otherwise be fresh pages every time (glibc hands large blocks back to the kernel on free), and first touches of
// fresh pages can cost more than the parsing: 27 ms instead of 1.2 ms for a 70k-point binary PCD on a
// virtualised host.
#include <string>

namespace canyon::io_detail {

enum class ScratchSlot { kFileBytes, kFieldBytes, kOutputBytes, kCount };

// Lends this thread's buffer for `slot` until the lease dies; a buffer grown past 64 MiB is released then, so
// one huge file does not pin its memory. Leasing a slot twice at once throws std::logic_error.
class ScratchLease {
 public:
  explicit ScratchLease(ScratchSlot slot);
  ~ScratchLease();
  ScratchLease(const ScratchLease&) = delete;
  ScratchLease& operator=(const ScratchLease&) = delete;

  std::string& bytes() { return *bytes_; }

 private:
  std::string* bytes_;
  bool* in_use_;
};

}  // namespace canyon::io_detail
