#include "cpu/isa.hpp"

#include <atomic>

namespace canyon::cpu {
namespace {

Isa detect() {
#if defined(CANYON_CPU_AVX2_KERNELS)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v3")) return Isa::kAvx2;
#endif
  return Isa::kBaseline;
}

std::atomic<int> forced{-1};  // an Isa, or -1: none forced

}  // namespace

Isa supported_isa() {
  static const Isa isa = detect();
  return isa;
}

Isa active_isa() {
  const int f = forced.load(std::memory_order_relaxed);
  return f < 0 ? supported_isa() : Isa(f);
}

bool force_isa(Isa isa) {
  if (isa == Isa::kAvx2 && supported_isa() != Isa::kAvx2) return false;
  forced.store(int(isa), std::memory_order_relaxed);
  return true;
}

const char* isa_name(Isa isa) { return isa == Isa::kAvx2 ? "avx2" : "baseline"; }

}  // namespace canyon::cpu
