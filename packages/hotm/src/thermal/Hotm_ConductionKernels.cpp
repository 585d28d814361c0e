#include "thermal/Hotm_ConductionKernels.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>
#include <cmath>
#include <limits>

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
}  // namespace

void CompressedGradients::assign(const std::int64_t* off, std::size_t np, const double* G, const int* nodes,
                                 const double* w, double* diag) {
  const std::size_t n = np ? static_cast<std::size_t>(off[np]) : 0;
  for (auto& v : q) v.resize(n);
  scale.resize(3 * np);
  std::int32_t* qk[3] = {q[0].data(), q[1].data(), q[2].data()};
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    if (b == e1) {
      for (int k = 0; k < 3; ++k) scale[3 * p + k] = 0;
      continue;
    }
    // The largest |component| and its entry: its mantissa (+-2^30) takes the closure.
    double mx[3] = {0, 0, 0};
    std::int64_t big[3] = {b, b, b};
    for (std::int64_t e = b; e < e1; ++e)
      for (int k = 0; k < 3; ++k) {
        const double a = std::abs(G[3 * e + k]);
        big[k] = a > mx[k] ? e : big[k];
        mx[k] = std::max(mx[k], a);
      }
    double inv[3];
    for (int k = 0; k < 3; ++k) {
      double sk = std::ldexp(mx[k], -30);  // |q| <= 2^30: room for the closure
      if (!(sk >= std::numeric_limits<double>::min())) sk = 0;  // zero (or below 1e-298: dropped)
      scale[3 * p + k] = sk;
      inv[k] = sk > 0 ? 1.0 / sk : 0.0;
    }
    std::int64_t sum[3] = {0, 0, 0};
    for (std::int64_t e = b; e < e1; ++e)
      for (int k = 0; k < 3; ++k) {
        const std::int32_t v = roundToInt(G[3 * e + k] * inv[k]);
        qk[k][e] = v;
        sum[k] += v;
      }
    for (int k = 0; k < 3; ++k) qk[k][big[k]] = static_cast<std::int32_t>(qk[k][big[k]] - sum[k]);  // the mantissas sum to zero
    if (diag) {  // while the point is in cache: as conductionDiagonal
      const double* sc = scale.data() + 3 * p;
      for (std::int64_t e = b; e < e1; ++e) {
        const double x = qk[0][e] * sc[0], y = qk[1][e] * sc[1], z = qk[2][e] * sc[2];
        diag[nodes[e]] += w[p] * (x * x + y * y + z * z);
      }
    }
  }
}

void conductionApply(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                     const double* xv, double* yv) {
  for (std::size_t p = 0; p < np; ++p) {
    // grad(x) at the point, with four partial sums per component: one sum would be bound by the latency of the
    // additions.
    const std::int64_t b = off[p], e1 = off[p + 1];
    double s0[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0};
    std::int64_t e = b;
    for (; e + 4 <= e1; e += 4)
      for (int u = 0; u < 4; ++u) {
        const double xa = xv[nodes[e + u]];
        const double* g = G + 3 * (e + u);
        s0[u] += g[0] * xa;
        s1[u] += g[1] * xa;
        s2[u] += g[2] * xa;
      }
    for (; e < e1; ++e) {
      const double xa = xv[nodes[e]];
      s0[0] += G[3 * e] * xa;
      s1[0] += G[3 * e + 1] * xa;
      s2[0] += G[3 * e + 2] * xa;
    }
    const double g0 = w[p] * ((s0[0] + s0[1]) + (s0[2] + s0[3]));
    const double g1 = w[p] * ((s1[0] + s1[1]) + (s1[2] + s1[3]));
    const double g2 = w[p] * ((s2[0] + s2[1]) + (s2[2] + s2[3]));
    for (std::int64_t e = b; e < e1; ++e) yv[nodes[e]] += G[3 * e] * g0 + G[3 * e + 1] * g1 + G[3 * e + 2] * g2;
  }
}

void conductionDiagonal(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                        double* diag) {
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      diag[nodes[e]] += w[p] * (G[3 * e] * G[3 * e] + G[3 * e + 1] * G[3 * e + 1] + G[3 * e + 2] * G[3 * e + 2]);
}

void conductionDiagonal(const std::int64_t* off, std::size_t np, const int* nodes, const CompressedGradients& g,
                        const double* w, double* diag) {
  const std::int32_t *qx = g.q[0].data(), *qy = g.q[1].data(), *qz = g.q[2].data();
  for (std::size_t p = 0; p < np; ++p) {
    const double* s = g.scale.data() + 3 * p;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double x = qx[e] * s[0], y = qy[e] * s[1], z = qz[e] * s[2];
      diag[nodes[e]] += w[p] * (x * x + y * y + z * z);
    }
  }
}

namespace {

bool forcePortable = false;

void applyCompressedPortable(const std::int64_t* off, std::size_t np, const int* nodes, const std::int32_t* qx,
                             const std::int32_t* qy, const std::int32_t* qz, const double* scale, const double* w,
                             const double* xv, double* yv) {
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    double s0[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0};
    std::int64_t e = b;
    for (; e + 4 <= e1; e += 4)
      for (int u = 0; u < 4; ++u) {
        const double xa = xv[nodes[e + u]];
        s0[u] += static_cast<double>(qx[e + u]) * xa;
        s1[u] += static_cast<double>(qy[e + u]) * xa;
        s2[u] += static_cast<double>(qz[e + u]) * xa;
      }
    for (; e < e1; ++e) {
      const double xa = xv[nodes[e]];
      s0[0] += static_cast<double>(qx[e]) * xa;
      s1[0] += static_cast<double>(qy[e]) * xa;
      s2[0] += static_cast<double>(qz[e]) * xa;
    }
    // grad(x) = scale * sum q x; the scatter's factor is scale * w grad(x).
    const double* sc = scale + 3 * p;
    const double h0 = sc[0] * (w[p] * (sc[0] * ((s0[0] + s0[1]) + (s0[2] + s0[3]))));
    const double h1 = sc[1] * (w[p] * (sc[1] * ((s1[0] + s1[1]) + (s1[2] + s1[3]))));
    const double h2 = sc[2] * (w[p] * (sc[2] * ((s2[0] + s2[1]) + (s2[2] + s2[3]))));
    for (std::int64_t e = b; e < e1; ++e)
      yv[nodes[e]] += static_cast<double>(qx[e]) * h0 + static_cast<double>(qy[e]) * h1 + static_cast<double>(qz[e]) * h2;
  }
}

// One support entry of the non-symmetric scatter, t its conduction term: with the correction s4[a] += (t - N xbv,
// N v) (xi_a . v_p is applied per node at the end), without it y[a] += t.
template <bool Corr>
inline void scatterGeneral(int a, double t, float nf, const double* v, double xbv, double* yv, double* s4) {
  if (Corr) {
    const double n = static_cast<double>(nf);
    double* q = s4 + 4 * static_cast<std::size_t>(a);
    q[0] += t - n * xbv;
    q[1] += n * v[0];
    q[2] += n * v[1];
    q[3] += n * v[2];
  } else {
    yv[a] += t;
  }
}

// The non-symmetric kernel on the compressed gradients: the gather adds sum n x when sigma is given (Sigma), the
// scatter the correction n_e (xi_a . v - xibar_p . v) when xi is (Corr). Four partial sums per component, as in
// the symmetric kernels (one sum would be bound by the latency of the additions).
template <bool Sigma, bool Corr>
void applyGeneralCompressedPortableT(const std::int64_t* off, std::size_t np, const int* nodes, const std::int32_t* qx,
                                     const std::int32_t* qy, const std::int32_t* qz, const double* scale,
                                     const float* nf, const double* w, const double* xi, const double* xibar,
                                     const double* sigma, const double* xv, double* yv, double* s4) {
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    double s0[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0}, sn[4] = {0, 0, 0, 0};
    std::int64_t e = b;
    for (; e + 4 <= e1; e += 4)
      for (int u = 0; u < 4; ++u) {
        const double xa = xv[nodes[e + u]];
        s0[u] += static_cast<double>(qx[e + u]) * xa;
        s1[u] += static_cast<double>(qy[e + u]) * xa;
        s2[u] += static_cast<double>(qz[e + u]) * xa;
        if (Sigma) sn[u] += static_cast<double>(nf[e + u]) * xa;
      }
    for (; e < e1; ++e) {
      const double xa = xv[nodes[e]];
      s0[0] += static_cast<double>(qx[e]) * xa;
      s1[0] += static_cast<double>(qy[e]) * xa;
      s2[0] += static_cast<double>(qz[e]) * xa;
      if (Sigma) sn[0] += static_cast<double>(nf[e]) * xa;
    }
    const double* sc = scale + 3 * p;
    double v[3] = {w[p] * (sc[0] * ((s0[0] + s0[1]) + (s0[2] + s0[3]))), w[p] * (sc[1] * ((s1[0] + s1[1]) + (s1[2] + s1[3]))),
                   w[p] * (sc[2] * ((s2[0] + s2[1]) + (s2[2] + s2[3])))};
    if (Sigma) {
      const double snp = (sn[0] + sn[1]) + (sn[2] + sn[3]);
      for (int k = 0; k < 3; ++k) v[k] += snp * sigma[3 * p + k];
    }
    const double h0 = sc[0] * v[0], h1 = sc[1] * v[1], h2 = sc[2] * v[2];
    const double xbv = Corr ? xibar[3 * p] * v[0] + xibar[3 * p + 1] * v[1] + xibar[3 * p + 2] * v[2] : 0.0;
    for (e = b; e < e1; ++e)
      scatterGeneral<Corr>(nodes[e], static_cast<double>(qx[e]) * h0 + static_cast<double>(qy[e]) * h1 + static_cast<double>(qz[e]) * h2,
                           nf[e], v, xbv, yv, s4);
  }
}

using GeneralKernel = void (*)(const std::int64_t*, std::size_t, const int*, const std::int32_t*, const std::int32_t*,
                               const std::int32_t*, const double*, const float*, const double*, const double*,
                               const double*, const double*, const double*, double*, double*);

void applyGeneralCompressedPortable(const std::int64_t* off, std::size_t np, const int* nodes, const std::int32_t* qx,
                                    const std::int32_t* qy, const std::int32_t* qz, const double* scale,
                                    const float* nf, const double* w, const double* xi, const double* xibar,
                                    const double* sigma, const double* xv, double* yv, double* s4) {
  const GeneralKernel k = sigma ? (xi ? applyGeneralCompressedPortableT<true, true> : applyGeneralCompressedPortableT<true, false>)
                                : (xi ? applyGeneralCompressedPortableT<false, true> : applyGeneralCompressedPortableT<false, false>);
  k(off, np, nodes, qx, qy, qz, scale, nf, w, xi, xibar, sigma, xv, yv, s4);
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HOTM_HAVE_AVX2_KERNEL 1
// The same sums as applyCompressedPortable: lane u of the accumulators holds the entries e = b + u (mod 4) of the
// point, the remainder goes to lane 0, and the scatter adds the entries in order.
__attribute__((target("avx2,fma"))) void applyCompressedAvx2(const std::int64_t* off, std::size_t np,
                                                             const int* nodes, const std::int32_t* qx,
                                                             const std::int32_t* qy, const std::int32_t* qz,
                                                             const double* scale, const double* w, const double* xv,
                                                             double* yv) {
#define HOTM_LOAD4(q) _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q)))
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    if (p + 1 < np) {  // the next point's streams start at new cache lines
      const std::int64_t n = off[p + 1];
      __builtin_prefetch(nodes + n + 16);
      __builtin_prefetch(qx + n + 16);
      __builtin_prefetch(qy + n + 16);
      __builtin_prefetch(qz + n + 16);
    }
    __m256d a0 = _mm256_setzero_pd(), a1 = _mm256_setzero_pd(), a2 = _mm256_setzero_pd();
    std::int64_t e = b;
    for (; e + 4 <= e1; e += 4) {
      // Four scalar loads: faster here than vgatherdpd.
      const __m256d x = _mm256_set_pd(xv[nodes[e + 3]], xv[nodes[e + 2]], xv[nodes[e + 1]], xv[nodes[e]]);
      a0 = _mm256_fmadd_pd(HOTM_LOAD4(qx + e), x, a0);
      a1 = _mm256_fmadd_pd(HOTM_LOAD4(qy + e), x, a1);
      a2 = _mm256_fmadd_pd(HOTM_LOAD4(qz + e), x, a2);
    }
    alignas(32) double s0[4], s1[4], s2[4];
    _mm256_store_pd(s0, a0);
    _mm256_store_pd(s1, a1);
    _mm256_store_pd(s2, a2);
    for (; e < e1; ++e) {
      const double xa = xv[nodes[e]];
      s0[0] = __builtin_fma(static_cast<double>(qx[e]), xa, s0[0]);
      s1[0] = __builtin_fma(static_cast<double>(qy[e]), xa, s1[0]);
      s2[0] = __builtin_fma(static_cast<double>(qz[e]), xa, s2[0]);
    }
    const double* sc = scale + 3 * p;
    const double h0 = sc[0] * (w[p] * (sc[0] * ((s0[0] + s0[1]) + (s0[2] + s0[3]))));
    const double h1 = sc[1] * (w[p] * (sc[1] * ((s1[0] + s1[1]) + (s1[2] + s1[3]))));
    const double h2 = sc[2] * (w[p] * (sc[2] * ((s2[0] + s2[1]) + (s2[2] + s2[3]))));
    const __m256d H0 = _mm256_set1_pd(h0), H1 = _mm256_set1_pd(h1), H2 = _mm256_set1_pd(h2);
    for (e = b; e + 4 <= e1; e += 4) {
      __m256d t = _mm256_mul_pd(HOTM_LOAD4(qx + e), H0);
      t = _mm256_fmadd_pd(HOTM_LOAD4(qy + e), H1, t);
      t = _mm256_fmadd_pd(HOTM_LOAD4(qz + e), H2, t);
      alignas(32) double v[4];
      _mm256_store_pd(v, t);
      yv[nodes[e]] += v[0];
      yv[nodes[e + 1]] += v[1];
      yv[nodes[e + 2]] += v[2];
      yv[nodes[e + 3]] += v[3];
    }
    for (; e < e1; ++e)
      yv[nodes[e]] += __builtin_fma(static_cast<double>(qz[e]), h2,
                                    __builtin_fma(static_cast<double>(qy[e]), h1, static_cast<double>(qx[e]) * h0));
  }
#undef HOTM_LOAD4
}

// The same sums as applyGeneralCompressedPortableT (lane u holds the entries e = b + u mod 4, the remainder lane 0).
template <bool Sigma, bool Corr>
__attribute__((target("avx2,fma"))) void applyGeneralCompressedAvx2T(
    const std::int64_t* off, std::size_t np, const int* nodes, const std::int32_t* qx, const std::int32_t* qy,
    const std::int32_t* qz, const double* scale, const float* nf, const double* w, const double* xi,
    const double* xibar, const double* sigma, const double* xv, double* yv, double* s4) {
#define HOTM_LOAD4(q) _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q)))
#define HOTM_LOAD4F(q) _mm256_cvtps_pd(_mm_loadu_ps(q))
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    if (p + 1 < np) {
      const std::int64_t n = off[p + 1];
      __builtin_prefetch(nodes + n + 16);
      __builtin_prefetch(qx + n + 16);
      __builtin_prefetch(qy + n + 16);
      __builtin_prefetch(qz + n + 16);
      __builtin_prefetch(nf + n + 16);
    }
    __m256d a0 = _mm256_setzero_pd(), a1 = _mm256_setzero_pd(), a2 = _mm256_setzero_pd(), an = _mm256_setzero_pd();
    std::int64_t e = b;
    for (; e + 4 <= e1; e += 4) {
      const __m256d x = _mm256_set_pd(xv[nodes[e + 3]], xv[nodes[e + 2]], xv[nodes[e + 1]], xv[nodes[e]]);
      a0 = _mm256_fmadd_pd(HOTM_LOAD4(qx + e), x, a0);
      a1 = _mm256_fmadd_pd(HOTM_LOAD4(qy + e), x, a1);
      a2 = _mm256_fmadd_pd(HOTM_LOAD4(qz + e), x, a2);
      if (Sigma) an = _mm256_fmadd_pd(HOTM_LOAD4F(nf + e), x, an);
    }
    alignas(32) double s0[4], s1[4], s2[4], sn[4];
    _mm256_store_pd(s0, a0);
    _mm256_store_pd(s1, a1);
    _mm256_store_pd(s2, a2);
    _mm256_store_pd(sn, an);
    for (; e < e1; ++e) {
      const double xa = xv[nodes[e]];
      s0[0] = __builtin_fma(static_cast<double>(qx[e]), xa, s0[0]);
      s1[0] = __builtin_fma(static_cast<double>(qy[e]), xa, s1[0]);
      s2[0] = __builtin_fma(static_cast<double>(qz[e]), xa, s2[0]);
      if (Sigma) sn[0] = __builtin_fma(static_cast<double>(nf[e]), xa, sn[0]);
    }
    const double* sc = scale + 3 * p;
    double v[3] = {w[p] * (sc[0] * ((s0[0] + s0[1]) + (s0[2] + s0[3]))), w[p] * (sc[1] * ((s1[0] + s1[1]) + (s1[2] + s1[3]))),
                   w[p] * (sc[2] * ((s2[0] + s2[1]) + (s2[2] + s2[3])))};
    if (Sigma) {
      const double snp = (sn[0] + sn[1]) + (sn[2] + sn[3]);
      for (int k = 0; k < 3; ++k) v[k] = __builtin_fma(snp, sigma[3 * p + k], v[k]);
    }
    const __m256d H0 = _mm256_set1_pd(sc[0] * v[0]), H1 = _mm256_set1_pd(sc[1] * v[1]), H2 = _mm256_set1_pd(sc[2] * v[2]);
    const double xbv = Corr ? xibar[3 * p] * v[0] + xibar[3 * p + 1] * v[1] + xibar[3 * p + 2] * v[2] : 0.0;
    // With the correction, s4[a] += (t - N xbv, N v) in one 4-wide add per entry (xi_a . v_p per node at the end).
    const __m256d NV = _mm256_set_pd(v[2], v[1], v[0], -xbv);
    for (e = b; e + 4 <= e1; e += 4) {
      __m256d t = _mm256_mul_pd(HOTM_LOAD4(qx + e), H0);
      t = _mm256_fmadd_pd(HOTM_LOAD4(qy + e), H1, t);
      t = _mm256_fmadd_pd(HOTM_LOAD4(qz + e), H2, t);
      alignas(32) double o[4];
      _mm256_store_pd(o, t);
      if (Corr) {
        alignas(32) double nn[4];
        _mm256_store_pd(nn, HOTM_LOAD4F(nf + e));
        for (int u = 0; u < 4; ++u) {
          double* q = s4 + 4 * static_cast<std::size_t>(nodes[e + u]);
          const __m256d add = _mm256_fmadd_pd(_mm256_set1_pd(nn[u]), NV, _mm256_set_pd(0.0, 0.0, 0.0, o[u]));
          _mm256_store_pd(q, _mm256_add_pd(_mm256_load_pd(q), add));
        }
      } else {
        yv[nodes[e]] += o[0];
        yv[nodes[e + 1]] += o[1];
        yv[nodes[e + 2]] += o[2];
        yv[nodes[e + 3]] += o[3];
      }
    }
    for (; e < e1; ++e)
      scatterGeneral<Corr>(nodes[e], static_cast<double>(qx[e]) * (sc[0] * v[0]) + static_cast<double>(qy[e]) * (sc[1] * v[1]) +
                                         static_cast<double>(qz[e]) * (sc[2] * v[2]),
                           nf[e], v, xbv, yv, s4);
  }
#undef HOTM_LOAD4
#undef HOTM_LOAD4F
}

void applyGeneralCompressedAvx2(const std::int64_t* off, std::size_t np, const int* nodes, const std::int32_t* qx,
                                const std::int32_t* qy, const std::int32_t* qz, const double* scale, const float* nf,
                                const double* w, const double* xi, const double* xibar, const double* sigma,
                                const double* xv, double* yv, double* s4) {
  const GeneralKernel k = sigma ? (xi ? applyGeneralCompressedAvx2T<true, true> : applyGeneralCompressedAvx2T<true, false>)
                                : (xi ? applyGeneralCompressedAvx2T<false, true> : applyGeneralCompressedAvx2T<false, false>);
  k(off, np, nodes, qx, qy, qz, scale, nf, w, xi, xibar, sigma, xv, yv, s4);
}

bool haveAvx2() {
  static const bool have = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return have;
}
#endif

}  // namespace

void conductionApply(const std::int64_t* off, std::size_t np, const int* nodes, const CompressedGradients& g,
                     const double* w, const double* x, double* y) {
#ifdef HOTM_HAVE_AVX2_KERNEL
  if (!forcePortable && haveAvx2()) {
    applyCompressedAvx2(off, np, nodes, g.q[0].data(), g.q[1].data(), g.q[2].data(), g.scale.data(), w, x, y);
    return;
  }
#endif
  applyCompressedPortable(off, np, nodes, g.q[0].data(), g.q[1].data(), g.q[2].data(), g.scale.data(), w, x, y);
}

const char* conductionKernelName() {
#ifdef HOTM_HAVE_AVX2_KERNEL
  if (!forcePortable && haveAvx2()) return "avx2";
#endif
  return "portable";
}

void conductionKernelForcePortable(bool portable) { forcePortable = portable; }

void conductionApplyGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                            const double* w, const JacobianExtras& ex, const double* x, double* y) {
  const bool corr = ex.xi && ex.xibar;
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    double g[3] = {0, 0, 0}, s = 0;
    for (std::int64_t e = b; e < e1; ++e) {
      const double xa = x[nodes[e]];
      g[0] += G[3 * e] * xa;
      g[1] += G[3 * e + 1] * xa;
      g[2] += G[3 * e + 2] * xa;
      if (ex.sigma) s += ex.N[e] * xa;
    }
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = w[p] * g[k] + (ex.sigma ? s * ex.sigma[3 * p + k] : 0.0);
    const double xbv = corr ? ex.xibar[3 * p] * v[0] + ex.xibar[3 * p + 1] * v[1] + ex.xibar[3 * p + 2] * v[2] : 0.0;
    for (std::int64_t e = b; e < e1; ++e) {
      const int a = nodes[e];
      double t = G[3 * e] * v[0] + G[3 * e + 1] * v[1] + G[3 * e + 2] * v[2];
      if (corr) {
        const double* xa = ex.xi + 3 * static_cast<std::size_t>(a);
        t += ex.N[e] * (xa[0] * v[0] + xa[1] * v[1] + xa[2] * v[2] - xbv);
      }
      y[a] += t;
    }
  }
}

void conductionDiagonalGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                               const double* w, const JacobianExtras& ex, double* diag) {
  const bool corr = ex.xi && ex.xibar;
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const int a = nodes[e];
      double u[3], t = 0;
      for (int k = 0; k < 3; ++k) u[k] = w[p] * G[3 * e + k] + (ex.sigma ? ex.N[e] * ex.sigma[3 * p + k] : 0.0);
      for (int k = 0; k < 3; ++k) {
        double gt = G[3 * e + k];
        if (corr) gt += ex.N[e] * (ex.xi[3 * static_cast<std::size_t>(a) + k] - ex.xibar[3 * p + k]);
        t += gt * u[k];
      }
      diag[a] += t;
    }
}

void CompressedGradients::assignShape(const double* N, std::size_t entries) {
  n.resize(entries);
  for (std::size_t e = 0; e < entries; ++e) n[e] = static_cast<float>(N[e]);
}

void conductionApplyGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const CompressedGradients& g,
                            const double* w, const JacobianExtras& ex, const double* x, double* y) {
  const double* xi = ex.xi && ex.xibar ? ex.xi : nullptr;
  // The correction's scratch: 4 doubles per node, 32-byte aligned (kept between products).
  static thread_local std::vector<double> scratch;
  double* s4 = nullptr;
  if (xi) {
    if (ex.numNodes == 0) throw std::invalid_argument("conductionApplyGeneral: JacobianExtras::numNodes is 0");
    scratch.assign(4 * ex.numNodes + 4, 0.0);
    s4 = scratch.data();
    while (reinterpret_cast<std::uintptr_t>(s4) % 32 != 0) ++s4;
  }
#ifdef HOTM_HAVE_AVX2_KERNEL
  if (!forcePortable && haveAvx2())
    applyGeneralCompressedAvx2(off, np, nodes, g.q[0].data(), g.q[1].data(), g.q[2].data(), g.scale.data(), g.n.data(),
                               w, xi, ex.xibar, ex.sigma, x, y, s4);
  else
#endif
    applyGeneralCompressedPortable(off, np, nodes, g.q[0].data(), g.q[1].data(), g.q[2].data(), g.scale.data(),
                                   g.n.data(), w, xi, ex.xibar, ex.sigma, x, y, s4);
  if (xi)
    for (std::size_t a = 0; a < ex.numNodes; ++a) {
      const double* q = s4 + 4 * a;
      const double* xa = xi + 3 * a;
      y[a] += q[0] + (xa[0] * q[1] + xa[1] * q[2] + xa[2] * q[3]);
    }
}

}  // namespace hotm
