// NDT's linearisation compiled a second time for x86-64 CPUs with AVX2 and BMI2 (cpu/linearize.cpp picks
// it at run time; cpu/isa.hpp). Every header comes before the target pragma, so the inline functions they
// define keep their baseline code wherever they are not inlined here, and what this file defines lives in
// namespace avx2: nothing it emits can stand in for a baseline symbol. cpu/ builds with -ffp-contract=off,
// so the wider instructions round every product and sum as the baseline does: the same bits.
#include "core/math/ndt_factor.hpp"
#include "cpu/cpu_types.hpp"
#include "cpu/fixed_chunk_reduce.hpp"
#include "cpu/voxel_pairs.hpp"

#pragma GCC push_options
#pragma GCC target("avx2,bmi,bmi2,lzcnt,movbe,popcnt,f16c")

namespace canyon::cpu::avx2 {

#include "cpu/ndt_linearize.inl"

}  // namespace canyon::cpu::avx2

#pragma GCC pop_options
