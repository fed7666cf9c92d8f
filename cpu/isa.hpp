#pragma once
// Which build of the kernels that have a second one (cpu/linearize_avx2.cpp) this process runs: the AVX2
// build where the CPU has x86-64-v3's instructions, the baseline x86-64 build elsewhere. Both give the same
// bits (tests/registration/test_cpu_isa.cpp); the choice only changes the speed.
namespace canyon::cpu {

enum class Isa { kBaseline, kAvx2 };

// What the CPU supports, found once.
Isa supported_isa();
// What the kernels use: supported_isa() unless forced.
Isa active_isa();
// For tests and benchmarks: run the given build (kAvx2 only where supported; returns false otherwise).
bool force_isa(Isa isa);

const char* isa_name(Isa isa);

}  // namespace canyon::cpu
