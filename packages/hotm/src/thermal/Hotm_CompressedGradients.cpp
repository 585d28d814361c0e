#include "thermal/Hotm_CompressedGradients.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/Hotm_HugePages.hpp"

namespace hotm {

namespace {

// Nearest integer (ties to even), |x| < 2^31; one instruction on x86-64 (std::lround is a library call).
inline std::int32_t roundToInt(double x) {
#if defined(__SSE2__) && (defined(__x86_64__) || defined(__i386__))
  return _mm_cvtsd_si32(_mm_set_sd(x));
#else
  return static_cast<std::int32_t>(std::nearbyint(x));
#endif
}

// One point's m entries in fixed point, straight into its groups (stride S words, the components at words w0,
// w0 + 4, w0 + 8 of a group, lane i % 4; the padding lanes of the last group zero), and the scales sc[k].
void compressPoint(const double* g, std::size_t m, std::int32_t* groups, int S, int w0, double* sc) {
  // The largest |component| and its entry: its mantissa (+-2^30) takes the closure.
  double mx[3] = {0, 0, 0};
  std::size_t big[3] = {0, 0, 0};
  for (std::size_t i = 0; i < m; ++i)
    for (int k = 0; k < 3; ++k) {
      const double a = std::abs(g[3 * i + k]);
      big[k] = a > mx[k] ? i : big[k];
      mx[k] = std::max(mx[k], a);
    }
  double inv[3];
  for (int k = 0; k < 3; ++k) {
    double sk = std::ldexp(mx[k], -30);  // |q| <= 2^30: room for the closure
    if (!(sk >= std::numeric_limits<double>::min())) sk = 0;  // zero (or below 1e-298: dropped)
    sc[k] = sk;
    inv[k] = sk > 0 ? 1.0 / sk : 0.0;
  }
  std::int64_t sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < m; ++i) {
    std::int32_t* d = groups + static_cast<std::size_t>(S) * (i / 4) + w0 + static_cast<int>(i % 4);
    for (int k = 0; k < 3; ++k) sum[k] += (d[4 * k] = roundToInt(g[3 * i + k] * inv[k]));
  }
  for (std::size_t i = m; i < (m + 3) / 4 * 4; ++i) {
    std::int32_t* d = groups + static_cast<std::size_t>(S) * (i / 4) + w0 + static_cast<int>(i % 4);
    for (int k = 0; k < 3; ++k) d[4 * k] = 0;
  }
  for (int k = 0; k < 3; ++k) {  // the mantissas sum to zero
    if (m == 0) break;
    std::int32_t& q = groups[static_cast<std::size_t>(S) * (big[k] / 4) + w0 + 4 * k + static_cast<int>(big[k] % 4)];
    q = static_cast<std::int32_t>(q - sum[k]);
  }
}

// The four 16-bit node indices at the end of a group.
inline void groupNodes(const std::int32_t* d, int stride, unsigned* id) {
  std::uint64_t v;
  std::memcpy(&v, d + stride - 2, sizeof v);
  for (int u = 0; u < 4; ++u) id[u] = static_cast<unsigned>((v >> (16 * u)) & 0xFFFFu);
}

bool forcePortable = false;

// The product on the points p0 <= p < p1 of one block (xv, yv: the block buffers):
//   v_p = w_p grad(x)_p (+ sigma_p sum_b n_b x_b with UseN),   y_a += T_pa . v_p,
// T the gradients themselves or the corrected ones (UseT, at word 12 of a group of stride S). Four partial sums
// per component (lane u of the groups): one sum would be bound by the latency of the additions.
template <int S, bool UseT, bool UseN>
void blockPortable(const std::int32_t* data, const std::int64_t* grp, std::size_t p0, std::size_t p1, const double* sq,
                   const double* st, const float* nf, const double* w, const double* sigma, const double* xv,
                   double* yv) {
  for (std::size_t p = p0; p < p1; ++p) {
    double s0[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0}, sn[4] = {0, 0, 0, 0};
    for (std::int64_t g = grp[p]; g < grp[p + 1]; ++g) {
      const std::int32_t* d = data + S * g;
      unsigned id[4];
      groupNodes(d, S, id);
      for (int u = 0; u < 4; ++u) {
        const double xa = xv[id[u]];
        s0[u] += static_cast<double>(d[u]) * xa;
        s1[u] += static_cast<double>(d[4 + u]) * xa;
        s2[u] += static_cast<double>(d[8 + u]) * xa;
        if (UseN) sn[u] += static_cast<double>(nf[4 * g + u]) * xa;
      }
    }
    const double* sc = sq + 3 * p;
    double v[3] = {w[p] * (sc[0] * ((s0[0] + s0[1]) + (s0[2] + s0[3]))), w[p] * (sc[1] * ((s1[0] + s1[1]) + (s1[2] + s1[3]))),
                   w[p] * (sc[2] * ((s2[0] + s2[1]) + (s2[2] + s2[3])))};
    if (UseN) {
      const double snp = (sn[0] + sn[1]) + (sn[2] + sn[3]);
      for (int k = 0; k < 3; ++k) v[k] += snp * sigma[3 * p + k];
    }
    const double h0 = st[3 * p] * v[0], h1 = st[3 * p + 1] * v[1], h2 = st[3 * p + 2] * v[2];
    for (std::int64_t g = grp[p]; g < grp[p + 1]; ++g) {
      const std::int32_t* d = data + S * g;
      const std::int32_t* t = d + (UseT ? 12 : 0);
      unsigned id[4];
      groupNodes(d, S, id);
      for (int u = 0; u < 4; ++u)
        yv[id[u]] += static_cast<double>(t[u]) * h0 + static_cast<double>(t[4 + u]) * h1 + static_cast<double>(t[8 + u]) * h2;
    }
  }
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HOTM_HAVE_AVX2_KERNEL 1
// The same sums as blockPortable, with fused multiply-adds.
template <int S, bool UseT, bool UseN>
__attribute__((target("avx2,fma"))) void blockAvx2(const std::int32_t* data, const std::int64_t* grp, std::size_t p0,
                                                   std::size_t p1, const double* sq, const double* st,
                                                   const float* nf, const double* w, const double* sigma,
                                                   const double* xv, double* yv) {
#define HOTM_LOAD4(q) _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q)))
  for (std::size_t p = p0; p < p1; ++p) {
    __m256d a0 = _mm256_setzero_pd(), a1 = _mm256_setzero_pd(), a2 = _mm256_setzero_pd(), an = _mm256_setzero_pd();
    for (std::int64_t g = grp[p]; g < grp[p + 1]; ++g) {
      const std::int32_t* d = data + S * g;
      unsigned id[4];
      groupNodes(d, S, id);
      // Four scalar loads: faster here than vgatherdpd.
      const __m256d x = _mm256_set_pd(xv[id[3]], xv[id[2]], xv[id[1]], xv[id[0]]);
      a0 = _mm256_fmadd_pd(HOTM_LOAD4(d), x, a0);
      a1 = _mm256_fmadd_pd(HOTM_LOAD4(d + 4), x, a1);
      a2 = _mm256_fmadd_pd(HOTM_LOAD4(d + 8), x, a2);
      if (UseN) an = _mm256_fmadd_pd(_mm256_cvtps_pd(_mm_loadu_ps(nf + 4 * g)), x, an);
    }
    alignas(32) double s0[4], s1[4], s2[4], sn[4];
    _mm256_store_pd(s0, a0);
    _mm256_store_pd(s1, a1);
    _mm256_store_pd(s2, a2);
    const double* sc = sq + 3 * p;
    double v[3] = {w[p] * (sc[0] * ((s0[0] + s0[1]) + (s0[2] + s0[3]))), w[p] * (sc[1] * ((s1[0] + s1[1]) + (s1[2] + s1[3]))),
                   w[p] * (sc[2] * ((s2[0] + s2[1]) + (s2[2] + s2[3])))};
    if (UseN) {
      _mm256_store_pd(sn, an);
      const double snp = (sn[0] + sn[1]) + (sn[2] + sn[3]);
      for (int k = 0; k < 3; ++k) v[k] = __builtin_fma(snp, sigma[3 * p + k], v[k]);
    }
    const __m256d H0 = _mm256_set1_pd(st[3 * p] * v[0]), H1 = _mm256_set1_pd(st[3 * p + 1] * v[1]),
                  H2 = _mm256_set1_pd(st[3 * p + 2] * v[2]);
    for (std::int64_t g = grp[p]; g < grp[p + 1]; ++g) {
      const std::int32_t* d = data + S * g;
      const std::int32_t* t = d + (UseT ? 12 : 0);
      unsigned id[4];
      groupNodes(d, S, id);
      __m256d o = _mm256_mul_pd(HOTM_LOAD4(t), H0);
      o = _mm256_fmadd_pd(HOTM_LOAD4(t + 4), H1, o);
      o = _mm256_fmadd_pd(HOTM_LOAD4(t + 8), H2, o);
      alignas(32) double r[4];
      _mm256_store_pd(r, o);
      yv[id[0]] += r[0];
      yv[id[1]] += r[1];
      yv[id[2]] += r[2];
      yv[id[3]] += r[3];
    }
  }
#undef HOTM_LOAD4
}

bool haveAvx2() {
  static const bool have = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return have;
}
#endif

bool useAvx2() {
#ifdef HOTM_HAVE_AVX2_KERNEL
  return !forcePortable && haveAvx2();
#else
  return false;
#endif
}

using BlockKernel = void (*)(const std::int32_t*, const std::int64_t*, std::size_t, std::size_t, const double*,
                             const double*, const float*, const double*, const double*, const double*, double*);

template <int S, bool UseT, bool UseN>
BlockKernel pick() {
#ifdef HOTM_HAVE_AVX2_KERNEL
  if (useAvx2()) return blockAvx2<S, UseT, UseN>;
#endif
  return blockPortable<S, UseT, UseN>;
}

BlockKernel blockKernel(bool corrected, bool useT, bool useN) {
  if (!corrected) return useN ? pick<CompressedGradients::kStride, false, true>() : pick<CompressedGradients::kStride, false, false>();
  constexpr int S = CompressedGradients::kStrideCorrected;
  return useT ? (useN ? pick<S, true, true>() : pick<S, true, false>()) : (useN ? pick<S, false, true>() : pick<S, false, false>());
}

// The blocks' buffers, kept between products.
std::vector<double>& buffer(int which, std::size_t n) {
  static thread_local std::vector<double> b[2];
  if (b[which].size() < n) b[which].resize(n);
  return b[which];
}

}  // namespace

const char* conductionKernelName() { return useAvx2() ? "avx2" : "portable"; }

void conductionKernelForcePortable(bool portable) { forcePortable = portable; }

void CompressedGradients::assign(const std::int64_t* off, std::size_t np, const double* G, const int* nodes,
                                 const Correction* corr, const double* N) {
  np_ = np;
  corrected_ = corr != nullptr;
  const int S = stride();
  // Blocks: each entry's place in its block's node list.
  if (!blocks_.build(off, np, nodes, blockPoints, 65536))
    throw std::invalid_argument("CompressedGradients: a point with more than 65536 support nodes");
  // Groups.
  group_.resize(np + 1);
  group_[0] = 0;
  for (std::size_t p = 0; p < np; ++p) group_[p + 1] = group_[p] + (off[p + 1] - off[p] + 3) / 4;
  const std::size_t ng = groups();
  reserveHuge(data_, static_cast<std::size_t>(S) * ng);
  data_.resize(static_cast<std::size_t>(S) * ng);
  scale_.resize(3 * np);
  tscale_.resize(corrected_ ? 3 * np : 0);
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p];
    const auto m = static_cast<std::size_t>(off[p + 1] - b);
    std::int32_t* groups = data_.data() + static_cast<std::size_t>(S) * static_cast<std::size_t>(group_[p]);
    compressPoint(G + 3 * b, m, groups, S, 0, scale_.data() + 3 * p);
    if (corrected_) {
      corrected_g_.resize(3 * m);
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t e = static_cast<std::size_t>(b) + i;
        const double* xa = corr->xi + 3 * static_cast<std::size_t>(nodes[e]);
        for (int k = 0; k < 3; ++k) corrected_g_[3 * i + k] = G[3 * e + k] + corr->N[e] * (xa[k] - corr->xibar[3 * p + k]);
      }
      compressPoint(corrected_g_.data(), m, groups, S, 12, tscale_.data() + 3 * p);
    }
    for (std::int64_t g = group_[p]; g < group_[p + 1]; ++g) {
      std::uint64_t v = 0;
      for (int u = 0; u < 4; ++u) {
        const std::size_t i = 4 * static_cast<std::size_t>(g - group_[p]) + static_cast<std::size_t>(u);
        if (i < m) v |= static_cast<std::uint64_t>(blocks_.local[static_cast<std::size_t>(b) + i]) << (16 * u);
      }
      std::memcpy(data_.data() + S * g + S - 2, &v, sizeof v);
    }
  }
  off_.assign(off, off + np + 1);
  n_.clear();
  if (N) assignShape(N);
}

void CompressedGradients::assignShape(const double* N) {
  reserveHuge(n_, 4 * groups());
  n_.assign(4 * groups(), 0.0f);
  for (std::size_t p = 0; p < np_; ++p)
    for (std::int64_t e = off_[p]; e < off_[p + 1]; ++e) n_[4 * static_cast<std::size_t>(group_[p]) + static_cast<std::size_t>(e - off_[p])] = static_cast<float>(N[e]);
}

std::int32_t CompressedGradients::mantissa(std::size_t p, std::size_t i, int k) const {
  if (k < 0 || k >= (corrected_ ? 6 : 3)) throw std::out_of_range("CompressedGradients::mantissa: no component " + std::to_string(k));
  const std::size_t g = static_cast<std::size_t>(group_[p]) + i / 4;
  return data_[stride() * g + static_cast<std::size_t>(k < 3 ? 4 * k : 12 + 4 * (k - 3)) + i % 4];
}

std::size_t CompressedGradients::bytes() const {
  return data_.capacity() * sizeof(std::int32_t) + (scale_.capacity() + tscale_.capacity()) * sizeof(double) +
         n_.capacity() * sizeof(float) + blocks_.bytes() + (group_.capacity() + off_.capacity()) * 8;
}

namespace {
// body(p0, p1, xb, yb) for each block (its points p0 <= p < p1) with x gathered into xb (when x is given) and yb
// zeroed, then adds yb into y.
template <class Body>
void forBlocks(const std::vector<int>& nodes, const std::vector<std::int64_t>& nodeStart,
               const std::vector<std::size_t>& pointStart, std::size_t maxNodes, const double* x, double* y, Body body) {
  double* xb = buffer(0, maxNodes).data();
  double* yb = buffer(1, maxNodes).data();
  for (std::size_t k = 0; k + 1 < pointStart.size(); ++k) {
    const int* bn = nodes.data() + nodeStart[k];
    const std::size_t nb = static_cast<std::size_t>(nodeStart[k + 1] - nodeStart[k]);
    if (nb == 0) continue;  // points without support entries
    if (x)
      for (std::size_t j = 0; j < nb; ++j) xb[j] = x[bn[j]];
    std::fill(yb, yb + nb, 0.0);
    body(pointStart[k], pointStart[k + 1], xb, yb);
    for (std::size_t j = 0; j < nb; ++j) y[bn[j]] += yb[j];
  }
}
}  // namespace

void CompressedGradients::apply(const double* w, const double* x, double* y) const {
  applyGeneral(w, JacobianExtras(), x, y);
}

void CompressedGradients::applyGeneral(const double* w, const JacobianExtras& ex, const double* x, double* y) const {
  const bool useT = ex.xi && ex.xibar;
  if (useT && !corrected_)
    throw std::invalid_argument("CompressedGradients::applyGeneral: the copy has no corrected test gradients");
  if (ex.sigma && !hasShape())
    throw std::invalid_argument("CompressedGradients::applyGeneral: the copy has no shape functions");
  const BlockKernel k = blockKernel(corrected_, useT, ex.sigma != nullptr);
  const double* st = useT ? tscale_.data() : scale_.data();
  forBlocks(blocks_.nodes, blocks_.nodeStart, blocks_.pointStart, blocks_.maxNodes, x, y,
            [&](std::size_t p0, std::size_t p1, const double* xb, double* yb) {
              k(data_.data(), group_.data(), p0, p1, scale_.data(), st, n_.data(), w, ex.sigma, xb, yb);
            });
}

void CompressedGradients::diagonal(const double* w, double* diag) const {
  JacobianExtras none;
  diagonalGeneral(w, none, diag);
}

void CompressedGradients::diagonalGeneral(const double* w, const JacobianExtras& ex, double* diag) const {
  const bool useT = ex.xi && ex.xibar;
  if (useT && !corrected_)
    throw std::invalid_argument("CompressedGradients::diagonalGeneral: the copy has no corrected test gradients");
  if (ex.sigma && !hasShape())
    throw std::invalid_argument("CompressedGradients::diagonalGeneral: the copy has no shape functions");
  const int S = stride();
  const int t0 = useT ? 12 : 0;
  const double* st = useT ? tscale_.data() : scale_.data();
  forBlocks(blocks_.nodes, blocks_.nodeStart, blocks_.pointStart, blocks_.maxNodes, nullptr, diag,
            [&](std::size_t p0, std::size_t p1, const double*, double* yb) {
              for (std::size_t p = p0; p < p1; ++p) {
                const double* sq = scale_.data() + 3 * p;
                const double* s2 = st + 3 * p;
                for (std::int64_t g = group_[p]; g < group_[p + 1]; ++g) {
                  const std::int32_t* d = data_.data() + S * g;
                  unsigned id[4];
                  groupNodes(d, S, id);
                  for (int u = 0; u < 4; ++u) {
                    double u0 = w[p] * (d[u] * sq[0]), u1 = w[p] * (d[4 + u] * sq[1]), u2 = w[p] * (d[8 + u] * sq[2]);
                    if (ex.sigma) {
                      const double n = static_cast<double>(n_[4 * static_cast<std::size_t>(g) + static_cast<std::size_t>(u)]);
                      u0 += n * ex.sigma[3 * p];
                      u1 += n * ex.sigma[3 * p + 1];
                      u2 += n * ex.sigma[3 * p + 2];
                    }
                    yb[id[u]] += (d[t0 + u] * s2[0]) * u0 + (d[t0 + 4 + u] * s2[1]) * u1 + (d[t0 + 8 + u] * s2[2]) * u2;
                  }
                }
              }
            });
}

}  // namespace hotm
