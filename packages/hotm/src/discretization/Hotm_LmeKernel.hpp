#pragma once
// Internal: the two compiled variants of the LME point kernel (Hotm_LmeKernel.inl) and whether the AVX2 one
// exists in this build. Used only by Hotm_LmeShapeFunctions.cpp, which picks one at run time.
#include "discretization/Hotm_LmeShapeFunctions.hpp"

#include <cstddef>
#include <cstdint>

namespace hotm {

// One material point. row: neighbour indices into nodeCoords (nullptr: nodes 0 .. n-1 in order). buffer: 5
// arrays of capacity doubles each (LmeWorkspace), capacity >= n rounded up to a multiple of 4.
#define HOTM_LME_KERNEL_DECLARE(ns)                                                                               \
  namespace ns {                                                                                                  \
  int kernelLanes();                                                                                              \
  /* the kernel's vectorised exp, y_i = exp(x_i) for x_i <= 709 (unit tests) */                                   \
  void expForTesting(const double* x, double* y, std::size_t n);                                                  \
  LmeResult evaluatePointKernel(const double* x, double h, int n, const double* nodeCoords,                       \
                                const std::int32_t* row, const LmeParameters& params, double logTolerance,        \
                                double* lambda, double* shape, double* gradient, double* buffer,                  \
                                std::size_t capacity);                                                            \
  }
HOTM_LME_KERNEL_DECLARE(lme_baseline)
HOTM_LME_KERNEL_DECLARE(lme_avx2)
#undef HOTM_LME_KERNEL_DECLARE

// True if Hotm_LmeKernelAvx2.cpp was compiled for AVX2 + FMA (GCC on x86-64); else lme_avx2 is the baseline code
// compiled a second time.
bool lmeAvx2KernelCompiled();

}  // namespace hotm
