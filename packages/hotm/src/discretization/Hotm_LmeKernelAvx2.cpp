// The AVX2 + FMA variant of the LME point kernel (Hotm_LmeKernel.inl), compiled for that target by a pragma so
// that the default build (plain x86-64) keeps its flags; Hotm_LmeShapeFunctions.cpp calls it only if the CPU
// reports both features (__builtin_cpu_supports, which also checks that the OS saves the AVX registers).
//
// Every header is included before the pragma: inline and template functions defined in headers then keep the
// baseline target even where they are instantiated below, so no weak symbol with AVX2 code can be picked by
// the linker for baseline code (GCC attaches the target of the point of definition).
#include "discretization/Hotm_LmeKernel.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx2,fma")
#define HOTM_LME_KERNEL_AVX2 1
namespace hotm {
namespace lme_avx2 {
#define HOTM_LME_KERNEL_NS lme_avx2
#include "discretization/Hotm_LmeKernel.inl"
#undef HOTM_LME_KERNEL_NS
}  // namespace lme_avx2
}  // namespace hotm
#undef HOTM_LME_KERNEL_AVX2
#pragma GCC pop_options

namespace hotm {
bool lmeAvx2KernelCompiled() { return true; }
}  // namespace hotm

#else  // other compilers / targets: the same kernel without the AVX2 target (lmeAvx2KernelCompiled() is false,
       // so the dispatcher keeps the baseline; a forced "avx2" still computes correctly)

namespace hotm {
namespace lme_avx2 {
#define HOTM_LME_KERNEL_NS lme_avx2
#include "discretization/Hotm_LmeKernel.inl"
#undef HOTM_LME_KERNEL_NS
}  // namespace lme_avx2
bool lmeAvx2KernelCompiled() { return false; }
}  // namespace hotm

#endif
