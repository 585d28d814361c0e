#include "thermal/Hotm_FactoredGradients.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/Hotm_HugePages.hpp"
#include "thermal/Hotm_CompressedGradients.hpp"  // conductionKernelName

namespace hotm {

namespace {

// 64-byte aligned scratch (the block buffers), kept between products.
double* buffer(int which, std::size_t n) {
  static thread_local std::vector<double> b[2];
  if (b[which].size() < n + 8) b[which].resize(n + 8);
  auto a = reinterpret_cast<std::uintptr_t>(b[which].data());
  return reinterpret_cast<double*>((a + 63) & ~std::uintptr_t(63));
}

// What a product needs besides the copy.
struct Args {
  const double* data;
  const std::int64_t* grp;
  const double* rows;
  const double* w;
  const double* sigma;  // or null
  const double* xibar;  // or null: no correction
};

// A group's four node offsets into the 4-wide block buffers (16-bit words inside the group's last double: read
// through a may_alias type, one load each).
typedef std::uint16_t __attribute__((may_alias)) AliasU16;
inline void groupOffsets(const double* d, std::uint16_t* o) {
  const auto* w = reinterpret_cast<const AliasU16*>(d + 4);
  for (int u = 0; u < 4; ++u) o[u] = w[u];
}

// The points p0 <= p < p1 of one block: xb holds x_a (X_a, 1) per block node; yb accumulates Y (4 per node) and,
// with the correction, zb accumulates Z (4 per node, the last unused). Four partial sums (lane u of the groups).
template <bool Corr, bool UseN>
void blockPortable(const Args& A, std::size_t p0, std::size_t p1, const double* xb, double* yb) {
  for (std::size_t p = p0; p < p1; ++p) {
    double acc[4][4] = {};
    for (std::int64_t g = A.grp[p]; g < A.grp[p + 1]; ++g) {
      const double* d = A.data + FactoredGradients::kStride * g;
      std::uint16_t o[4];
      groupOffsets(d, o);
      for (int u = 0; u < 4; ++u)
        for (int c = 0; c < 4; ++c) acc[u][c] += d[u] * xb[o[u] + c];
    }
    double s[4];
    for (int c = 0; c < 4; ++c) s[c] = (acc[0][c] + acc[1][c]) + (acc[2][c] + acc[3][c]);
    const double* R = A.rows + 12 * p;
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = A.w[p] * (((R[4 * k] * s[0] + R[4 * k + 1] * s[1]) + R[4 * k + 2] * s[2]) + R[4 * k + 3] * s[3]);
    if (UseN)
      for (int k = 0; k < 3; ++k) v[k] += A.sigma[3 * p + k] * s[3];
    double q[4];
    for (int c = 0; c < 4; ++c) q[c] = (R[c] * v[0] + R[4 + c] * v[1]) + R[8 + c] * v[2];
    double z[3] = {0, 0, 0};
    if (Corr) {
      const double* xb3 = A.xibar + 3 * p;
      q[3] -= (xb3[0] * v[0] + xb3[1] * v[1]) + xb3[2] * v[2];
      for (int k = 0; k < 3; ++k) z[k] = v[k];
    }
    for (std::int64_t g = A.grp[p]; g < A.grp[p + 1]; ++g) {
      const double* d = A.data + FactoredGradients::kStride * g;
      std::uint16_t o[4];
      groupOffsets(d, o);
      for (int u = 0; u < 4; ++u) {
        double* y = yb + (Corr ? 2 * o[u] : o[u]);
        for (int c = 0; c < 4; ++c) y[c] += d[u] * q[c];
        if (Corr)
          for (int c = 0; c < 3; ++c) y[4 + c] += d[u] * z[c];
      }
    }
  }
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define HOTM_HAVE_AVX2_FACTORED 1
// Point p's forward sweep with AVX2/FMA: v_p, and Q_p = [A_p | b_p]^T v_p (with the correction, its last number
// minus xibar_p . v_p). The same sums as blockPortable, with fused multiply-adds.
template <bool Corr, bool UseN>
__attribute__((target("avx2,fma"))) inline __m256d pointAvx2(const Args& A, std::size_t p, const double* xb, double* v) {
  __m256d a0 = _mm256_setzero_pd(), a1 = a0, a2 = a0, a3 = a0;
  for (std::int64_t g = A.grp[p]; g < A.grp[p + 1]; ++g) {
    const double* d = A.data + FactoredGradients::kStride * g;
    std::uint16_t o[4];
    groupOffsets(d, o);
    a0 = _mm256_fmadd_pd(_mm256_broadcast_sd(d), _mm256_load_pd(xb + o[0]), a0);
    a1 = _mm256_fmadd_pd(_mm256_broadcast_sd(d + 1), _mm256_load_pd(xb + o[1]), a1);
    a2 = _mm256_fmadd_pd(_mm256_broadcast_sd(d + 2), _mm256_load_pd(xb + o[2]), a2);
    a3 = _mm256_fmadd_pd(_mm256_broadcast_sd(d + 3), _mm256_load_pd(xb + o[3]), a3);
  }
  alignas(32) double s[4];
  _mm256_store_pd(s, _mm256_add_pd(_mm256_add_pd(a0, a1), _mm256_add_pd(a2, a3)));
  const double* R = A.rows + 12 * p;
  for (int k = 0; k < 3; ++k)
    v[k] = A.w[p] * __builtin_fma(R[4 * k + 3], s[3], __builtin_fma(R[4 * k + 2], s[2], __builtin_fma(R[4 * k + 1], s[1], R[4 * k] * s[0])));
  if (UseN)
    for (int k = 0; k < 3; ++k) v[k] = __builtin_fma(A.sigma[3 * p + k], s[3], v[k]);
  __m256d Q = _mm256_fmadd_pd(_mm256_loadu_pd(R + 8), _mm256_set1_pd(v[2]),
                              _mm256_fmadd_pd(_mm256_loadu_pd(R + 4), _mm256_set1_pd(v[1]),
                                              _mm256_mul_pd(_mm256_loadu_pd(R), _mm256_set1_pd(v[0]))));
  if (Corr) {
    const double* xb3 = A.xibar + 3 * p;
    const double t = __builtin_fma(xb3[2], v[2], __builtin_fma(xb3[1], v[1], xb3[0] * v[0]));
    Q = _mm256_sub_pd(Q, _mm256_set_pd(t, 0, 0, 0));
  }
  return Q;
}

template <bool Corr, bool UseN>
__attribute__((target("avx2,fma"))) void blockAvx2(const Args& A, std::size_t p0, std::size_t p1, const double* xb,
                                                   double* yb) {
  for (std::size_t p = p0; p < p1; ++p) {
    double v[3];
    const __m256d Q = pointAvx2<Corr, UseN>(A, p, xb, v);
    const __m256d Z = _mm256_set_pd(0, v[2], v[1], v[0]);
    for (std::int64_t g = A.grp[p]; g < A.grp[p + 1]; ++g) {
      const double* d = A.data + FactoredGradients::kStride * g;
      std::uint16_t o[4];
      groupOffsets(d, o);
      for (int u = 0; u < 4; ++u) {
        const __m256d n = _mm256_broadcast_sd(d + u);
        double* y = yb + (Corr ? 2 * o[u] : o[u]);
        _mm256_store_pd(y, _mm256_fmadd_pd(n, Q, _mm256_load_pd(y)));
        if (Corr) _mm256_store_pd(y + 4, _mm256_fmadd_pd(n, Z, _mm256_load_pd(y + 4)));
      }
    }
  }
}

// The corrected product with AVX-512: Y and Z of a node side by side, one 8-wide update per entry (16% faster
// than two 4-wide ones at 74,788 nodes).
template <bool UseN>
__attribute__((target("avx512f,avx2,fma"))) void blockAvx512Corr(const Args& A, std::size_t p0, std::size_t p1,
                                                                 const double* xb, double* yb) {
  for (std::size_t p = p0; p < p1; ++p) {
    double v[3];
    const __m256d Q = pointAvx2<true, UseN>(A, p, xb, v);
    alignas(64) double qz[8] = {0, 0, 0, 0, v[0], v[1], v[2], 0};
    _mm256_store_pd(qz, Q);
    const __m512d QZ = _mm512_load_pd(qz);
    for (std::int64_t g = A.grp[p]; g < A.grp[p + 1]; ++g) {
      const double* d = A.data + FactoredGradients::kStride * g;
      std::uint16_t o[4];
      groupOffsets(d, o);
      for (int u = 0; u < 4; ++u) {
        double* y = yb + 2 * o[u];
        _mm512_store_pd(y, _mm512_fmadd_pd(_mm512_set1_pd(d[u]), QZ, _mm512_load_pd(y)));
      }
    }
  }
}

bool haveAvx512() {
  static const bool have = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return have;
}
#endif

using BlockKernel = void (*)(const Args&, std::size_t, std::size_t, const double*, double*);

template <bool Corr, bool UseN>
BlockKernel pick() {
#ifdef HOTM_HAVE_AVX2_FACTORED
  if (std::strcmp(conductionKernelName(), "avx2") == 0) {
    if (Corr && FactoredGradients::allowAvx512 && haveAvx512()) return blockAvx512Corr<UseN>;
    return blockAvx2<Corr, UseN>;
  }
#endif
  return blockPortable<Corr, UseN>;
}

}  // namespace

bool FactoredGradients::assign(const std::int64_t* off, std::size_t np, const double* G, const double* N,
                               const int* nodes, const double* X) {
  np_ = 0;
  fitError_ = 0;
  worstPoint_ = -1;
  if (!blocks_.build(off, np, nodes, blockPoints, kMaxBlockNodes)) {  // a support too wide for 16-bit offsets
    clear();
    fitError_ = std::numeric_limits<double>::infinity();
    return false;
  }
  // Block-relative positions (the centre: the mean of the block's nodes).
  blockX_.resize(4 * blocks_.nodes.size());
  std::vector<double> centre(3 * numBlocks());
  for (std::size_t k = 0; k < numBlocks(); ++k) {
    double c[3] = {0, 0, 0};
    const std::int64_t j0 = blocks_.nodeStart[k], j1 = blocks_.nodeStart[k + 1];
    for (std::int64_t j = j0; j < j1; ++j)
      for (int i = 0; i < 3; ++i) c[i] += X[3 * static_cast<std::size_t>(blocks_.nodes[j]) + i];
    for (int i = 0; i < 3; ++i) centre[3 * k + i] = j1 > j0 ? c[i] / static_cast<double>(j1 - j0) : 0.0;
    for (std::int64_t j = j0; j < j1; ++j) {
      for (int i = 0; i < 3; ++i) blockX_[4 * j + i] = X[3 * static_cast<std::size_t>(blocks_.nodes[j]) + i] - centre[3 * k + i];
      blockX_[4 * j + 3] = 1.0;
    }
  }
  group_.resize(np + 1);
  group_[0] = 0;
  for (std::size_t p = 0; p < np; ++p) group_[p + 1] = group_[p] + (off[p + 1] - off[p] + 3) / 4;
  const auto ng = static_cast<std::size_t>(group_[np]);
  reserveHuge(data_, kStride * ng);
  data_.resize(kStride * ng);
  rows_.resize(12 * np);
  for (std::size_t k = 0; k < numBlocks(); ++k) {
    const double* bx = blockX_.data() + 4 * blocks_.nodeStart[k];
    for (std::size_t p = blocks_.pointStart[k]; p < blocks_.pointStart[k + 1]; ++p) {
      const std::int64_t b = off[p];
      const auto m = static_cast<std::size_t>(off[p + 1] - b);
      const double* g = G + 3 * b;
      const double* n = N + b;
      const std::uint16_t* loc = blocks_.local.data() + b;
      // The fit, in the point's own coordinates U = (X - Xbar) / hs.
      double sn = 0, xbar[3] = {0, 0, 0}, gmax = 0;
      for (std::size_t i = 0; i < m; ++i) {
        sn += n[i];
        for (int c = 0; c < 3; ++c) {
          xbar[c] += n[i] * bx[4 * loc[i] + c];
          gmax = std::max(gmax, std::abs(g[3 * i + c]));
        }
      }
      double* R = rows_.data() + 12 * p;
      std::fill(R, R + 12, 0.0);
      bool ok = true;
      if (gmax > 0) {
        for (int c = 0; c < 3; ++c) xbar[c] = sn != 0 ? xbar[c] / sn : 0.0;
        double hs2 = 0;
        for (std::size_t i = 0; i < m; ++i)
          for (int c = 0; c < 3; ++c) hs2 = std::max(hs2, std::abs(bx[4 * loc[i] + c] - xbar[c]));
        const double hs = hs2 > 0 ? hs2 : 1.0;
        Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
        Eigen::Matrix<double, 4, 3> rhs = Eigen::Matrix<double, 4, 3>::Zero();
        for (std::size_t i = 0; i < m; ++i) {
          Eigen::Vector4d r;
          for (int c = 0; c < 3; ++c) r[c] = n[i] * (bx[4 * loc[i] + c] - xbar[c]) / hs;
          r[3] = n[i];
          M.selfadjointView<Eigen::Lower>().rankUpdate(r);
          for (int c = 0; c < 3; ++c) rhs.col(c) += g[3 * i + c] * r;
        }
        Eigen::LDLT<Eigen::Matrix4d> f(M.selfadjointView<Eigen::Lower>());
        Eigen::Matrix<double, 4, 3> coef = f.solve(rhs);
        if (f.info() != Eigen::Success || !coef.allFinite()) ok = false;
        // G_pa,c = N_pa (A_c . X_a + b_c): A_c = coef(0:3, c) / hs, b_c = coef(3, c) - A_c . Xbar.
        for (int c = 0; c < 3 && ok; ++c) {
          double bc = coef(3, c);
          for (int i = 0; i < 3; ++i) {
            R[4 * c + i] = coef(i, c) / hs;
            bc -= R[4 * c + i] * xbar[i];
          }
          R[4 * c + 3] = bc;
        }
        double worst = ok ? 0.0 : std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < m && ok; ++i) {
          const double* xa = bx + 4 * loc[i];
          for (int c = 0; c < 3; ++c) {
            const double fit = n[i] * (((R[4 * c] * xa[0] + R[4 * c + 1] * xa[1]) + R[4 * c + 2] * xa[2]) + R[4 * c + 3]);
            worst = std::max(worst, std::abs(fit - g[3 * i + c]) / gmax);
          }
        }
        if (!(worst <= fitTolerance)) ok = false;
        if (!(worst <= fitError_)) {
          fitError_ = worst;
          worstPoint_ = static_cast<long long>(p);
        }
      }
      if (!ok) {
        clear();
        return false;
      }
      // N itself (double), and the node offsets into the 4-wide block buffers.
      for (std::int64_t gi = group_[p]; gi < group_[p + 1]; ++gi) {
        double* d = data_.data() + kStride * gi;
        std::uint16_t o[4] = {0, 0, 0, 0};
        for (int u = 0; u < 4; ++u) {
          const std::size_t i = 4 * static_cast<std::size_t>(gi - group_[p]) + static_cast<std::size_t>(u);
          d[u] = i < m ? n[i] : 0.0;
          if (i < m) o[u] = static_cast<std::uint16_t>(4 * loc[i]);
        }
        std::memcpy(d + 4, o, sizeof o);
      }
    }
  }
  np_ = np;
  return true;
}

void FactoredGradients::clear() {
  np_ = 0;
  group_.assign(1, 0);
  std::vector<double>().swap(data_);
  std::vector<double>().swap(rows_);
  std::vector<double>().swap(blockX_);
  blocks_.clear();
}

double FactoredGradients::shape(std::size_t p, std::size_t i) const {
  return data_[kStride * (static_cast<std::size_t>(group_[p]) + i / 4) + i % 4];
}

void FactoredGradients::gradient(std::size_t p, std::size_t i, double* g) const {
  const double* d = data_.data() + kStride * (static_cast<std::size_t>(group_[p]) + i / 4);
  std::uint16_t o[4];
  groupOffsets(d, o);
  std::size_t k = 0;
  while (blocks_.pointStart[k + 1] <= p) ++k;
  const double* xa = blockX_.data() + 4 * blocks_.nodeStart[k] + o[i % 4];
  const double* R = rows_.data() + 12 * p;
  for (int c = 0; c < 3; ++c)
    g[c] = d[i % 4] * (((R[4 * c] * xa[0] + R[4 * c + 1] * xa[1]) + R[4 * c + 2] * xa[2]) + R[4 * c + 3]);
}

std::size_t FactoredGradients::bytes() const {
  return (data_.capacity() + rows_.capacity() + blockX_.capacity()) * sizeof(double) + group_.capacity() * 8 +
         blocks_.bytes();
}

void FactoredGradients::apply(const double* w, const double* x, double* y) const {
  applyGeneral(w, JacobianExtras(), x, y);
}

void FactoredGradients::applyGeneral(const double* w, const JacobianExtras& ex, const double* x, double* y) const {
  const bool corr = ex.xi && ex.xibar;
  const bool useN = ex.sigma != nullptr;
  const BlockKernel kern = corr ? (useN ? pick<true, true>() : pick<true, false>()) : (useN ? pick<false, true>() : pick<false, false>());
  const Args A{data_.data(), group_.data(), rows_.data(), w, ex.sigma, corr ? ex.xibar : nullptr};
  const std::size_t ys = corr ? 8 : 4;  // yb per node: Y, and Z beside it with the correction
  double* xb = buffer(0, 4 * blocks_.maxNodes);
  double* yb = buffer(1, ys * blocks_.maxNodes);
  for (std::size_t k = 0; k < numBlocks(); ++k) {
    const int* bn = blocks_.nodes.data() + blocks_.nodeStart[k];
    const double* bx = blockX_.data() + 4 * blocks_.nodeStart[k];
    const std::size_t nb = static_cast<std::size_t>(blocks_.nodeStart[k + 1] - blocks_.nodeStart[k]);
    if (nb == 0) continue;
    for (std::size_t j = 0; j < nb; ++j) {
      const double xa = x[bn[j]];
      for (int c = 0; c < 4; ++c) xb[4 * j + c] = xa * bx[4 * j + c];
    }
    std::fill(yb, yb + ys * nb, 0.0);
    kern(A, blocks_.pointStart[k], blocks_.pointStart[k + 1], xb, yb);
    for (std::size_t j = 0; j < nb; ++j) {
      const double* Y = yb + ys * j;
      const double* xa = bx + 4 * j;
      double s = ((xa[0] * Y[0] + xa[1] * Y[1]) + xa[2] * Y[2]) + Y[3];
      if (corr) {
        const double* xi = ex.xi + 3 * static_cast<std::size_t>(bn[j]);
        s += (xi[0] * Y[4] + xi[1] * Y[5]) + xi[2] * Y[6];
      }
      y[bn[j]] += s;
    }
  }
}

void FactoredGradients::diagonalGeneral(const double* w, const JacobianExtras& ex, double* diag) const {
  const bool corr = ex.xi && ex.xibar;
  for (std::size_t k = 0; k < numBlocks(); ++k) {
    const int* bn = blocks_.nodes.data() + blocks_.nodeStart[k];
    const double* bx = blockX_.data() + 4 * blocks_.nodeStart[k];
    for (std::size_t p = blocks_.pointStart[k]; p < blocks_.pointStart[k + 1]; ++p) {
      const double* R = rows_.data() + 12 * p;
      for (std::int64_t g = group_[p]; g < group_[p + 1]; ++g) {
        const double* d = data_.data() + kStride * g;
        std::uint16_t o[4];
        groupOffsets(d, o);
        for (int u = 0; u < 4; ++u) {
          if (d[u] == 0) continue;
          const double* xa = bx + o[u];
          const double n = d[u];
          double gr[3], t[3], v[3];
          for (int c = 0; c < 3; ++c) gr[c] = n * (((R[4 * c] * xa[0] + R[4 * c + 1] * xa[1]) + R[4 * c + 2] * xa[2]) + R[4 * c + 3]);
          for (int c = 0; c < 3; ++c) {
            v[c] = w[p] * gr[c] + (ex.sigma ? ex.sigma[3 * p + c] * n : 0.0);
            t[c] = gr[c];
          }
          const int a = bn[o[u] / 4];
          if (corr) {
            const double* xi = ex.xi + 3 * static_cast<std::size_t>(a);
            for (int c = 0; c < 3; ++c) t[c] += n * (xi[c] - ex.xibar[3 * p + c]);
          }
          diag[a] += (t[0] * v[0] + t[1] * v[1]) + t[2] * v[2];
        }
      }
    }
  }
}

}  // namespace hotm
