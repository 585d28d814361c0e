#include "discretization/Hotm_LmeShapeFunctions.hpp"

#include "discretization/Hotm_LmeKernel.hpp"
#include "discretization/Hotm_NeighborSearch.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace hotm {

// The kernel for the project's compile target (SSE2 at the default x86-64). Hotm_LmeKernelAvx2.cpp compiles the
// same code for AVX2 + FMA.
namespace lme_baseline {
#define HOTM_LME_KERNEL_NS lme_baseline
#include "discretization/Hotm_LmeKernel.inl"
#undef HOTM_LME_KERNEL_NS
}  // namespace lme_baseline

namespace {

double logSupportTolerance(const LmeParameters& params) {
  return params.supportTolerance > 0.0 ? std::log(params.supportTolerance)
                                       : -std::numeric_limits<double>::infinity();
}

// ---------------------------------------------------------------------------------------------------------------
// Run-time kernel choice: AVX2 + FMA if compiled and the CPU (and OS) support it, else the baseline. The
// environment variable HOTM_LME_KERNEL=baseline|avx2 overrides the automatic choice (benchmarks, tests); an
// unavailable or unknown value falls back to the automatic one.

using PointKernel = LmeResult (*)(const double*, double, int, const double*, const std::int32_t*,
                                  const LmeParameters&, double, double*, double*, double*, double*, std::size_t);

bool cpuHasAvx2Fma() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

LmeKernelVariant automaticVariant() {
  const bool avx2 = lmeKernelAvailable(LmeKernelVariant::Avx2);
  if (const char* env = std::getenv("HOTM_LME_KERNEL")) {
    const std::string v(env);
    if (v == "baseline") return LmeKernelVariant::Baseline;
    if (v == "avx2" && avx2) return LmeKernelVariant::Avx2;
  }
  return avx2 ? LmeKernelVariant::Avx2 : LmeKernelVariant::Baseline;
}

std::atomic<int>& selectedVariant() {
  static std::atomic<int> v{static_cast<int>(automaticVariant())};
  return v;
}

PointKernel pointKernel() {
  return static_cast<LmeKernelVariant>(selectedVariant().load(std::memory_order_relaxed)) == LmeKernelVariant::Avx2
             ? &lme_avx2::evaluatePointKernel
             : &lme_baseline::evaluatePointKernel;
}

}  // namespace

bool lmeKernelAvailable(LmeKernelVariant variant) {
  switch (variant) {
    case LmeKernelVariant::Auto:
    case LmeKernelVariant::Baseline: return true;
    case LmeKernelVariant::Avx2: {
      static const bool available = lmeAvx2KernelCompiled() && cpuHasAvx2Fma();
      return available;
    }
  }
  return false;
}

bool selectLmeKernel(LmeKernelVariant variant) {
  if (!lmeKernelAvailable(variant)) return false;
  if (variant == LmeKernelVariant::Auto) variant = automaticVariant();
  selectedVariant().store(static_cast<int>(variant), std::memory_order_relaxed);
  return true;
}

LmeKernelVariant selectedLmeKernel() {
  return static_cast<LmeKernelVariant>(selectedVariant().load(std::memory_order_relaxed));
}

const char* toString(LmeKernelVariant variant) {
  switch (variant) {
    case LmeKernelVariant::Auto: return "auto";
    case LmeKernelVariant::Baseline: return "baseline";
    case LmeKernelVariant::Avx2: return "avx2";
  }
  return "unknown";
}

void validate(const LmeParameters& params) {
  if (!(params.gamma > 0.0) || !std::isfinite(params.gamma))
    throw std::invalid_argument("LME: gamma must be positive and finite");
  if (!(params.supportTolerance >= 0.0 && params.supportTolerance < 1.0))
    throw std::invalid_argument("LME: supportTolerance must be in [0, 1)");
  if (!(params.newtonTolerance > 0.0)) throw std::invalid_argument("LME: newtonTolerance must be positive");
  if (params.maxNewtonIterations < 0) throw std::invalid_argument("LME: maxNewtonIterations must be >= 0");
}

const char* toString(LmeStatus status) {
  switch (status) {
    case LmeStatus::Converged: return "Converged";
    case LmeStatus::NotConverged: return "NotConverged";
    case LmeStatus::OutsideConvexHull: return "OutsideConvexHull";
    case LmeStatus::TooFewNeighbors: return "TooFewNeighbors";
    case LmeStatus::SingularHessian: return "SingularHessian";
    case LmeStatus::InvalidInput: return "InvalidInput";
  }
  return "unknown";
}

int lmeVectorLanes() {
  return selectedLmeKernel() == LmeKernelVariant::Avx2 ? lme_avx2::kernelLanes() : lme_baseline::kernelLanes();
}

double lmeBeta(double h, const LmeParameters& params) { return params.gamma / (h * h); }

double cutoffRadius(double h, const LmeParameters& params) {
  if (!(params.supportTolerance > 0.0)) return std::numeric_limits<double>::infinity();
  return h * std::sqrt(-std::log(params.supportTolerance) / params.gamma);
}

void LmeWorkspace::reserve(std::size_t maxNeighbors) {
  constexpr std::size_t kPad = 4;   // the kernels pad their buffers to a multiple of 4 doubles
  const std::size_t padded = std::max<std::size_t>(kPad, (maxNeighbors + kPad - 1) / kPad * kPad);
  if (padded <= capacity_) return;
  capacity_ = padded;
  buffer_.assign(5 * capacity_, 0.0);
}

LmeResult evaluateLme(const double* x, double h, const double* nodeCoords, int numNodes,
                      const LmeParameters& params, double* lambda, double* shape, double* gradient,
                      LmeWorkspace& workspace) {
  validate(params);
  const int n = std::max(numNodes, 0);
  workspace.reserve(static_cast<std::size_t>(n));
  return pointKernel()(x, h, n, nodeCoords, nullptr, params, logSupportTolerance(params), lambda, shape, gradient,
                       workspace.data(), workspace.capacity());
}

LmeResult evaluateLme(const double* x, double h, const double* nodeCoords, int numNodes,
                      const LmeParameters& params, double* lambda, double* shape, double* gradient) {
  LmeWorkspace workspace;
  return evaluateLme(x, h, nodeCoords, numNodes, params, lambda, shape, gradient, workspace);
}

LmeBatchStatistics evaluateLmeBatch(const LmeParameters& params, std::size_t numPoints, const double* pointCoords,
                                    const double* spacing, const double* nodeCoords, const std::int64_t* offsets,
                                    const std::int32_t* indices, double* lambda, double* shape, double* gradient,
                                    int* iterations, LmeStatus* status) {
  validate(params);
  LmeBatchStatistics stats;
  stats.numPoints = static_cast<std::int64_t>(numPoints);
  std::int64_t maxRow = 0;
  for (std::size_t p = 0; p < numPoints; ++p) maxRow = std::max(maxRow, offsets[p + 1] - offsets[p]);
  if (maxRow > std::numeric_limits<int>::max()) throw std::invalid_argument("LME batch: neighbour row too long");
  LmeWorkspace workspace;   // one allocation per batch, none per point
  workspace.reserve(static_cast<std::size_t>(maxRow));
  const double logTolerance = logSupportTolerance(params);
  const PointKernel kernel = pointKernel();

  for (std::size_t p = 0; p < numPoints; ++p) {
    const std::int64_t begin = offsets[p];
    const int n = static_cast<int>(offsets[p + 1] - begin);
    const std::int32_t* row = indices + begin;
    const LmeResult res = kernel(pointCoords + 3 * p, spacing[p], n, nodeCoords, row, params, logTolerance,
                                 lambda + 3 * p, shape + begin, gradient ? gradient + 3 * begin : nullptr,
                                 workspace.data(), workspace.capacity());
    if (iterations) iterations[p] = res.iterations;
    if (status) status[p] = res.status;
    stats.totalIterations += res.iterations;
    stats.maxIterations = std::max(stats.maxIterations, res.iterations);
    switch (res.status) {
      case LmeStatus::Converged: ++stats.converged; break;
      case LmeStatus::NotConverged: ++stats.notConverged; break;
      case LmeStatus::OutsideConvexHull: ++stats.outsideConvexHull; break;
      case LmeStatus::TooFewNeighbors: ++stats.tooFewNeighbors; break;
      case LmeStatus::SingularHessian: ++stats.singularHessian; break;
      case LmeStatus::InvalidInput: ++stats.invalidInput; break;
    }
  }
  return stats;
}

void computeLmeSpacing(const double* pointCoords, std::size_t numPoints, const double* nodeCoords,
                       std::size_t numNodes, double* spacing, int kNode, int kPoint) {
  if (kNode < 1 || kPoint < 1) throw std::invalid_argument("computeLmeSpacing: kNode and kPoint must be >= 1");
  if (numNodes < 2) throw std::invalid_argument("computeLmeSpacing: needs at least two nodes");
  // Coincident nodes (distance below 1e-12 of the box size) do not count as neighbours of each other.
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t a = 0; a < numNodes; ++a)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], nodeCoords[3 * a + d]);
      hi[d] = std::max(hi[d], nodeCoords[3 * a + d]);
    }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double coincident = std::max(1e-12 * diagonal, std::numeric_limits<double>::min());
  std::vector<double> nodeSpacing(numNodes);
  meanDistanceToNearestNodes(nodeCoords, numNodes, nodeCoords, numNodes, kNode, coincident, nodeSpacing.data());

  const std::size_t k = static_cast<std::size_t>(kPoint);
  std::vector<std::int32_t> nearest(k * numPoints);
  std::vector<double> dist(k * numPoints);
  findNearestNodes(pointCoords, numPoints, nodeCoords, numNodes, kPoint, 0.0, nearest.data(), dist.data());
  for (std::size_t p = 0; p < numPoints; ++p) {
    double sum = 0.0;
    int used = 0;
    for (std::size_t j = 0; j < k; ++j)
      if (nearest[k * p + j] >= 0) {
        sum += nodeSpacing[static_cast<std::size_t>(nearest[k * p + j])];
        ++used;
      }
    spacing[p] = used > 0 ? sum / used : 0.0;
  }
}

}  // namespace hotm
