#include "thermal/Hotm_SymmetricCorrection.hpp"

#include <Teuchos_Array.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include <Eigen/Dense>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#define HOTM_SYMMETRIC_AVX2 1
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "core/Hotm_HugePages.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "discretization/Hotm_SupportComponents.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_CompressedGradients.hpp"
#include "thermal/Hotm_LinearCoarseSpace.hpp"
#include "thermal/Hotm_ColumnCg.hpp"

namespace hotm {

namespace {

using PointFrames = SymmetricCorrectionFrames;

// The corrected gradients G^ for xi in two sweeps per point over its support: the first gathers sum N dx,
// sum N dx dx^T, sum N xi and sum N dx xi^T (dx = x_a - s, s the point's position x_p, which the LME reproduces:
// sum N dx ~ 0 and C = sum N dx dx^T - (sum N dx)(sum N dx)^T loses no digits; or, when the frames are given,
// xbar_p), the second writes G^. Node data interleaved as q8 = (xi0, xi1, xi2, 0, x, y, z, 0) per overlap
// node (one cache line per support entry). With newFrames the point frames are computed (and stored in f) in
// the same sweep, else taken from f. acc (8 per overlap node, or null): += (V_p G^_a, 0, V_p g_a, 0), the two
// halves of the divergence-theorem residual.
struct PointSums {  // the first sweep's sums; P[dir][component], C2[dir][dir] = sum N dx dx^T
  double m1[3], xib[3], P[3][3], C2[3][3];
};

// From the first sweep's sums: the frames (if new) and M = E^T C^-1 (M[component][dir]), E = P - m1 xibar^T.
inline void pointMatrices(const PointSums& ps, const double s[3], bool newFrames, double* xb, double* Ci, double M[3][3]) {
  if (newFrames) {
    // C = sum N (x - xbar)(x - xbar)^T = C2 - m1 m1^T (sum N = 1); an LME support spans 3D (the point lies
    // inside the hull of its nodes), so C is positive definite.
    const double* m1 = ps.m1;
    const double c00 = ps.C2[0][0] - m1[0] * m1[0], c01 = ps.C2[0][1] - m1[0] * m1[1], c02 = ps.C2[0][2] - m1[0] * m1[2];
    const double c11 = ps.C2[1][1] - m1[1] * m1[1], c12 = ps.C2[1][2] - m1[1] * m1[2], c22 = ps.C2[2][2] - m1[2] * m1[2];
    const double a00 = c11 * c22 - c12 * c12, a01 = c02 * c12 - c01 * c22, a02 = c01 * c12 - c02 * c11;
    const double a11 = c00 * c22 - c02 * c02, a12 = c01 * c02 - c00 * c12, a22 = c00 * c11 - c01 * c01;
    const double inv = 1.0 / (c00 * a00 + c01 * a01 + c02 * a02);
    Ci[0] = a00 * inv, Ci[1] = a01 * inv, Ci[2] = a02 * inv;
    Ci[3] = a01 * inv, Ci[4] = a11 * inv, Ci[5] = a12 * inv;
    Ci[6] = a02 * inv, Ci[7] = a12 * inv, Ci[8] = a22 * inv;
    for (int k = 0; k < 3; ++k) xb[k] = s[k] + m1[k];
  }
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int i = 0; i < 3; ++i) v += (ps.P[i][k] - ps.m1[i] * ps.xib[k]) * Ci[3 * i + j];
      M[k][j] = v;
    }
}

void correctedPassPortable(const LocalDiscretization& d, const MeshfreeConnectivity& c, const double* q8, bool newFrames,
                           PointFrames& f, double* Gh, double* acc) {
  const std::size_t np = c.numPoints();
  const std::int64_t* off = c.offsets().data();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* G = c.gradient().data();
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t e0 = off[p], e1 = off[p + 1];
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = newFrames ? d.mpX[3 * p + k] : f.xbar[3 * p + k];
    PointSums ps = {};
    for (std::int64_t e = e0; e < e1; ++e) {
      const double* q = q8 + 8 * static_cast<std::size_t>(nodes[e]);
      const double n = N[e];
      const double dx[3] = {q[4] - s[0], q[5] - s[1], q[6] - s[2]};
      for (int i = 0; i < 3; ++i) {
        const double nd = n * dx[i];
        ps.m1[i] += nd;
        ps.xib[i] += n * q[i];
        for (int k = 0; k < 3; ++k) {
          ps.P[i][k] += nd * q[k];
          ps.C2[i][k] += nd * dx[k];
        }
      }
    }
    double* xb = &f.xbar[3 * p];
    double* Ci = &f.cinv[9 * p];
    double M[3][3];
    pointMatrices(ps, s, newFrames, xb, Ci, M);
    const double V = d.mpVolume[p];
    for (std::int64_t e = e0; e < e1; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double* q = q8 + 8 * a;
      const double dx[3] = {q[4] - xb[0], q[5] - xb[1], q[6] - xb[2]};
      const double n = N[e];
      const double* g = G + 3 * e;
      double* gh = Gh + 3 * e;
      for (int k = 0; k < 3; ++k) gh[k] = g[k] + n * (q[k] - ps.xib[k] - (M[k][0] * dx[0] + M[k][1] * dx[1] + M[k][2] * dx[2]));
      if (acc) {
        double* y = acc + 8 * a;
        for (int k = 0; k < 3; ++k) {
          y[k] += V * gh[k];
          y[4 + k] += V * g[k];
        }
      }
    }
  }
}

#ifdef HOTM_SYMMETRIC_AVX2
// The same with AVX2 and FMA: a node's xi and its position are one 4-wide vector each, and so is a G^ entry.
__attribute__((target("avx2,fma"))) void correctedPassAvx2(const LocalDiscretization& d, const MeshfreeConnectivity& c,
                                                           const double* q8, bool newFrames, PointFrames& f, double* Gh,
                                                           double* acc) {
  const std::size_t np = c.numPoints();
  const std::int64_t* off = c.offsets().data();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* G = c.gradient().data();
  const __m256i three = _mm256_set_epi64x(0, -1, -1, -1);
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t e0 = off[p], e1 = off[p + 1];
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = newFrames ? d.mpX[3 * p + k] : f.xbar[3 * p + k];
    const __m256d sv = _mm256_set_pd(0.0, s[2], s[1], s[0]);
    __m256d m1 = _mm256_setzero_pd(), xib = m1, P0 = m1, P1 = m1, P2 = m1, C0 = m1, C1 = m1, C2 = m1;
    for (std::int64_t e = e0; e < e1; ++e) {
      const double* q = q8 + 8 * static_cast<std::size_t>(nodes[e]);
      const __m256d n = _mm256_set1_pd(N[e]);
      const __m256d u = _mm256_loadu_pd(q);
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(q + 4), sv);
      const __m256d nd = _mm256_mul_pd(n, dx);
      m1 = _mm256_add_pd(m1, nd);
      xib = _mm256_fmadd_pd(n, u, xib);
      const __m256d n0 = _mm256_permute4x64_pd(nd, 0x00), n1 = _mm256_permute4x64_pd(nd, 0x55),
                    n2 = _mm256_permute4x64_pd(nd, 0xAA);
      P0 = _mm256_fmadd_pd(n0, u, P0);
      P1 = _mm256_fmadd_pd(n1, u, P1);
      P2 = _mm256_fmadd_pd(n2, u, P2);
      C0 = _mm256_fmadd_pd(n0, dx, C0);
      C1 = _mm256_fmadd_pd(n1, dx, C1);
      C2 = _mm256_fmadd_pd(n2, dx, C2);
    }
    alignas(32) double t[8][4];
    _mm256_store_pd(t[0], m1);
    _mm256_store_pd(t[1], xib);
    _mm256_store_pd(t[2], P0);
    _mm256_store_pd(t[3], P1);
    _mm256_store_pd(t[4], P2);
    _mm256_store_pd(t[5], C0);
    _mm256_store_pd(t[6], C1);
    _mm256_store_pd(t[7], C2);
    PointSums ps;
    for (int i = 0; i < 3; ++i) {
      ps.m1[i] = t[0][i];
      ps.xib[i] = t[1][i];
      for (int k = 0; k < 3; ++k) {
        ps.P[i][k] = t[2 + i][k];
        ps.C2[i][k] = t[5 + i][k];
      }
    }
    double* xb = &f.xbar[3 * p];
    double* Ci = &f.cinv[9 * p];
    double M[3][3];
    pointMatrices(ps, s, newFrames, xb, Ci, M);
    // Columns of M (lanes: components) and the point's xbar and xibar.
    const __m256d M0 = _mm256_set_pd(0.0, M[2][0], M[1][0], M[0][0]), M1 = _mm256_set_pd(0.0, M[2][1], M[1][1], M[0][1]),
                  M2 = _mm256_set_pd(0.0, M[2][2], M[1][2], M[0][2]);
    const __m256d xbv = _mm256_set_pd(0.0, xb[2], xb[1], xb[0]);
    const __m256d V = _mm256_set1_pd(d.mpVolume[p]);
    for (std::int64_t e = e0; e < e1; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double* q = q8 + 8 * a;
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(q + 4), xbv);
      __m256d m = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x00), M0, xib);
      m = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x55), M1, m);
      m = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0xAA), M2, m);
      const __m256d g = _mm256_maskload_pd(G + 3 * e, three);
      const __m256d gh = _mm256_fmadd_pd(_mm256_set1_pd(N[e]), _mm256_sub_pd(_mm256_loadu_pd(q), m), g);
      _mm256_maskstore_pd(Gh + 3 * e, three, gh);
      if (acc) {
        double* y = acc + 8 * a;
        _mm256_storeu_pd(y, _mm256_fmadd_pd(V, gh, _mm256_loadu_pd(y)));
        _mm256_storeu_pd(y + 4, _mm256_fmadd_pd(V, g, _mm256_loadu_pd(y + 4)));
      }
    }
  }
}
#endif

// The diagonal of L on the overlap nodes (partial sums): L_aa = sum_p V_p N_a (1 - N_a - N_a q), q = dx^T C^-1 dx.
void diagonalOfL(const LocalDiscretization& d, const MeshfreeConnectivity& c, const PointFrames& f, double* dg) {
  const std::int64_t* off = c.offsets().data();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* X = c.nodePositions().data();
  for (std::size_t p = 0; p < c.numPoints(); ++p) {
    const double V = d.mpVolume[p];
    const double* xb = &f.xbar[3 * p];
    const double* Ci = &f.cinv[9 * p];
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double dx[3] = {X[3 * a] - xb[0], X[3 * a + 1] - xb[1], X[3 * a + 2] - xb[2]};
      double q = 0;
      for (int i = 0; i < 3; ++i) q += dx[i] * (Ci[3 * i] * dx[0] + Ci[3 * i + 1] * dx[1] + Ci[3 * i + 2] * dx[2]);
      dg[a] += V * N[e] * (1.0 - N[e] - N[e] * q);
    }
  }
}

// The point loops of y = L u on interleaved node data q = (u0, u1, u2, 0, x, y, z, 0) per node and
// y = (y0, y1, y2, 0) per node (one random access per entry and array; the padding lets AVX2 read a node's value
// or position as one vector). Portable version.
void pointLoopsPortable(const LocalDiscretization& d, const MeshfreeConnectivity& c, const PointFrames& f,
                        const double* q8, double* y4) {
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  for (std::size_t p = 0; p < c.numPoints(); ++p) {
    const double* xb = &f.xbar[3 * p];
    double ub[3] = {0, 0, 0}, E[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // E[dir][component]
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double* q = q8 + 8 * static_cast<std::size_t>(nodes[e]);
      const double dx[3] = {q[4] - xb[0], q[5] - xb[1], q[6] - xb[2]};
      for (int k = 0; k < 3; ++k) {
        const double nu = N[e] * q[k];
        ub[k] += nu;
        for (int i = 0; i < 3; ++i) E[i][k] += dx[i] * nu;
      }
    }
    double CE[3][3];  // C^-1 E
    const double* Ci = &f.cinv[9 * p];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) CE[i][k] = Ci[3 * i] * E[0][k] + Ci[3 * i + 1] * E[1][k] + Ci[3 * i + 2] * E[2][k];
    const double V = d.mpVolume[p];
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double* q = q8 + 8 * a;
      const double dx[3] = {q[4] - xb[0], q[5] - xb[1], q[6] - xb[2]};
      const double s = V * N[e];
      for (int k = 0; k < 3; ++k) y4[4 * a + k] += s * (q[k] - ub[k] - (dx[0] * CE[0][k] + dx[1] * CE[1][k] + dx[2] * CE[2][k]));
    }
  }
}

#ifdef HOTM_SYMMETRIC_AVX2
// The same with AVX2 and FMA: a node's three components (and its position) are one 4-wide vector. The first
// sweep keeps two sets of sums (even and odd entries): with one, each entry waits for the previous FMA's result
// (the loop is latency-bound, perf: most of the operator's time).
__attribute__((target("avx2,fma"))) void pointLoopsAvx2(const LocalDiscretization& d, const MeshfreeConnectivity& c,
                                                        const PointFrames& f, const double* q8, double* y4) {
  const std::int64_t* off = c.offsets().data();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* xbar = f.xbar.data();
  const double* cinv = f.cinv.data();
  const double* vol = d.mpVolume.data();
  const std::size_t np = c.numPoints();
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t e0 = off[p], e1 = off[p + 1];
    const double* xb = xbar + 3 * p;
    const __m256d xbv = _mm256_set_pd(0.0, xb[2], xb[1], xb[0]);
    __m256d ub = _mm256_setzero_pd(), E0 = ub, E1 = ub, E2 = ub;  // E_i: row i (direction), lanes the components
    __m256d ubB = ub, E0B = ub, E1B = ub, E2B = ub;
    std::int64_t e = e0;
    for (; e + 1 < e1; e += 2) {
      const double* q = q8 + 8 * static_cast<std::size_t>(nodes[e]);
      const double* qB = q8 + 8 * static_cast<std::size_t>(nodes[e + 1]);
      const __m256d nu = _mm256_mul_pd(_mm256_set1_pd(N[e]), _mm256_loadu_pd(q));
      const __m256d nuB = _mm256_mul_pd(_mm256_set1_pd(N[e + 1]), _mm256_loadu_pd(qB));
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(q + 4), xbv);
      const __m256d dxB = _mm256_sub_pd(_mm256_loadu_pd(qB + 4), xbv);
      ub = _mm256_add_pd(ub, nu);
      ubB = _mm256_add_pd(ubB, nuB);
      E0 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x00), nu, E0);
      E0B = _mm256_fmadd_pd(_mm256_permute4x64_pd(dxB, 0x00), nuB, E0B);
      E1 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x55), nu, E1);
      E1B = _mm256_fmadd_pd(_mm256_permute4x64_pd(dxB, 0x55), nuB, E1B);
      E2 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0xAA), nu, E2);
      E2B = _mm256_fmadd_pd(_mm256_permute4x64_pd(dxB, 0xAA), nuB, E2B);
    }
    if (e < e1) {
      const double* q = q8 + 8 * static_cast<std::size_t>(nodes[e]);
      const __m256d nu = _mm256_mul_pd(_mm256_set1_pd(N[e]), _mm256_loadu_pd(q));
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(q + 4), xbv);
      ub = _mm256_add_pd(ub, nu);
      E0 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x00), nu, E0);
      E1 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x55), nu, E1);
      E2 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0xAA), nu, E2);
    }
    ub = _mm256_add_pd(ub, ubB);
    E0 = _mm256_add_pd(E0, E0B);
    E1 = _mm256_add_pd(E1, E1B);
    E2 = _mm256_add_pd(E2, E2B);
    const double* Ci = cinv + 9 * p;
    // CE_i = sum_j Ci[i][j] E_j (row i of C^-1 E).
    const __m256d CE0 = _mm256_fmadd_pd(_mm256_set1_pd(Ci[0]), E0, _mm256_fmadd_pd(_mm256_set1_pd(Ci[1]), E1, _mm256_mul_pd(_mm256_set1_pd(Ci[2]), E2)));
    const __m256d CE1 = _mm256_fmadd_pd(_mm256_set1_pd(Ci[3]), E0, _mm256_fmadd_pd(_mm256_set1_pd(Ci[4]), E1, _mm256_mul_pd(_mm256_set1_pd(Ci[5]), E2)));
    const __m256d CE2 = _mm256_fmadd_pd(_mm256_set1_pd(Ci[6]), E0, _mm256_fmadd_pd(_mm256_set1_pd(Ci[7]), E1, _mm256_mul_pd(_mm256_set1_pd(Ci[8]), E2)));
    const double V = vol[p];
    for (e = e0; e < e1; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double* q = q8 + 8 * a;
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(q + 4), xbv);
      __m256d t = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x00), CE0, ub);
      t = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x55), CE1, t);
      t = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0xAA), CE2, t);
      const __m256d r = _mm256_sub_pd(_mm256_loadu_pd(q), t);
      double* y = y4 + 4 * a;
      _mm256_storeu_pd(y, _mm256_fmadd_pd(_mm256_set1_pd(V * N[e]), r, _mm256_loadu_pd(y)));
    }
  }
}

// The conduction kernels' choice (thermal/Hotm_CompressedGradients: AVX2 where the CPU has it; tests force the
// portable one).
bool useAvx2() { return std::strcmp(conductionKernelName(), "avx2") == 0; }
#endif

void correctedPass(const LocalDiscretization& d, const MeshfreeConnectivity& c, const double* q8, bool newFrames,
                   PointFrames& f, double* Gh, double* acc) {
  if (newFrames) {
    f.xbar.resize(3 * c.numPoints());
    f.cinv.resize(9 * c.numPoints());
  }
#ifdef HOTM_SYMMETRIC_AVX2
  if (useAvx2()) return correctedPassAvx2(d, c, q8, newFrames, f, Gh, acc);
#endif
  correctedPassPortable(d, c, q8, newFrames, f, Gh, acc);
}

// Y = L X on the owned map, three columns (see the header). xs and ys are the caller's scratch for one solve (xs
// empty at its start: it then gets the node positions).
void applyL(const LocalDiscretization& d, const MeshfreeConnectivity& c, const PointFrames& f, const mv_t& Xo, mv_t& Xov,
            mv_t& Yov, mv_t& Y, std::vector<double>& xs, std::vector<double>& ys) {
  Xov.doImport(Xo, *d.nodeImporter, Tpetra::INSERT);
  const double* X = c.nodePositions().data();
  {
    auto x = Xov.getLocalViewHost(Tpetra::Access::ReadOnly);
    const std::size_t nl = x.extent(0);
    if (xs.size() != 8 * nl) {  // the first application of a solve: the positions, fixed during it, once
      xs.assign(8 * nl, 0.0);
      for (std::size_t a = 0; a < nl; ++a)
        for (int k = 0; k < 3; ++k) xs[8 * a + 4 + k] = X[3 * a + k];
    }
    ys.assign(4 * nl, 0.0);
    for (std::size_t a = 0; a < nl; ++a)
      for (int k = 0; k < 3; ++k) xs[8 * a + k] = x(a, k);
  }
#ifdef HOTM_SYMMETRIC_AVX2
  if (useAvx2()) pointLoopsAvx2(d, c, f, xs.data(), ys.data());
  else
#endif
    pointLoopsPortable(d, c, f, xs.data(), ys.data());
  sumIntoOwners(ys, 4, Yov, Y, *d.nodeImporter);
}

}  // namespace

SymmetricCorrection::SymmetricCorrection(double tolerance, int maxIterations, bool twoLevel, double cellFactor,
                                         int maxAggregates, double reuseTolerance, int extrapolation)
    : tolerance_(tolerance), reuseTolerance_(std::max(tolerance, reuseTolerance)), maxIterations_(maxIterations),
      twoLevel_(twoLevel), cellFactor_(cellFactor), maxAggregates_(maxAggregates),
      extrapolation_(std::max(0, std::min(extrapolation, 2))) {}

SymmetricCorrection::~SymmetricCorrection() = default;

struct SymmetricCorrection::Work {
  const map_t *owned = nullptr, *overlap = nullptr;  // the maps these were made for
  Teuchos::RCP<mv_t> Xs, rhs, R, sums, ov, ov2, Yov, acc, invDiag, dOv, Xd, Re;
  std::vector<double> q8, a8, xs, ys, dg;
};

void SymmetricCorrection::saveCoarse(std::vector<double>& global, std::vector<double>& nodal) const {
  global.assign({coarseRate_, coarseStale_ ? 1.0 : 0.0, coarse_ ? 1.0 : 0.0});
  if (coarse_) coarse_->save(global, nodal);
  else nodal.assign(nodal.size(), 0.0);
}

void SymmetricCorrection::loadCoarse(const LocalDiscretization& d, const std::vector<double>& global,
                                     const std::vector<double>& nodal) {
  coarseRate_ = global.size() > 0 ? global[0] : 0.0;
  coarseStale_ = global.size() > 1 && global[1] != 0.0;
  if (global.size() > 2 && global[2] != 0.0) {
    if (!coarse_) coarse_ = std::make_unique<LinearAggregationCoarseSpace>();
    coarse_->load(d, global, 3, nodal);
  } else {
    coarse_.reset();
  }
  ++coarseVersion_;
}

SymmetricCorrectionStats SymmetricCorrection::compute(const LocalDiscretization& d, const MeshfreeConnectivity& c,
                                                      bool replay) {
  const LO no = d.numOwnedNodes, nl = d.numOverlapNodes();
  const double* X = c.nodePositions().data();
  const auto& comm = *d.ownedNodeMap->getComm();
  // Multivectors and arrays kept from call to call while the maps are the same (a fresh block's first touch is
  // page faults, which cost as much as the passes here).
  if (!work_ || work_->owned != d.ownedNodeMap.get() || work_->overlap != d.overlapNodeMap.get()) {
    work_ = std::make_unique<Work>();
    work_->owned = d.ownedNodeMap.get();
    work_->overlap = d.overlapNodeMap.get();
    for (auto* m : {&work_->Xs, &work_->rhs, &work_->R}) *m = Teuchos::rcp(new mv_t(d.ownedNodeMap, 3));
    for (auto* m : {&work_->ov, &work_->ov2, &work_->Yov}) *m = Teuchos::rcp(new mv_t(d.overlapNodeMap, 3));
    work_->acc = Teuchos::rcp(new mv_t(d.overlapNodeMap, 6));
    work_->sums = Teuchos::rcp(new mv_t(d.ownedNodeMap, 6));
    work_->invDiag = Teuchos::rcp(new mv_t(d.ownedNodeMap, 1));
    work_->dOv = Teuchos::rcp(new mv_t(d.overlapNodeMap, 1));
  }
  Work& w = *work_;
  mv_t& Xs = *w.Xs;
  warm_.restore(d.nodeGid, no, Xs);
  const bool sameNodes = warm_.gid.size() == static_cast<std::size_t>(no) &&
                         std::equal(warm_.gid.begin(), warm_.gid.end(), d.nodeGid.begin());
  // The start: the last xi, moved toward its extrapolation in the call count from the calls before it when they
  // solved (quadratic after three solves in a row, on the same owned nodes and support components), as the nodes
  // move smoothly from step to step. How far: per column the step t in [0, 1] along d = x_ext - x that makes the
  // defect R(x + t d) = R(x) + t (R(x_ext) - R(x)) smallest (G^ is affine in xi, column by column), at the cost of
  // a second pass. With the full step always (t = 1) the errors CG leaves in its slow modes are extrapolated as
  // well and grow without bound: on the mechanics suite's spinning block (c_momentum) the start's defect grew
  // from 1e-4 to 3e3 in 70 steps and the two-level CG diverged. Not across a change of the support components
  // (bodies seizing each other: xi jumps there; restart_contact's CG diverged from the extrapolated start).
  const SupportComponents comps = supportComponents(d, c);
  const bool sameComponents = comps.count == history_.components;
  const int order = sameNodes && sameComponents ? std::min(extrapolation_, history_.count - 1) : 0;
  mv_t &ov = *w.ov, &ov2 = *w.ov2;
  std::vector<double>& q8 = w.q8;  // (xi, 0, x, 0) per overlap node
  q8.assign(8 * static_cast<std::size_t>(nl), 0.0);
  for (std::size_t a = 0; a < static_cast<std::size_t>(nl); ++a)
    for (int k = 0; k < 3; ++k) q8[8 * a + 4 + k] = X[3 * a + k];
  const auto gatherXi = [&] {
    ov.doImport(Xs, *d.nodeImporter, Tpetra::INSERT);
    auto x = ov.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < nl; ++a)
      for (int k = 0; k < 3; ++k) q8[8 * static_cast<std::size_t>(a) + k] = x(a, k);
  };
  reserveHuge(gradients_, c.gradient().size());  // first touched below: huge pages fault 7 times cheaper
  gradients_.resize(c.gradient().size());
  mv_t &acc = *w.acc, &sums = *w.sums;
  mv_t &rhs = *w.rhs, &R = *w.R;
  // G^ at Xs and the defect there into Rout: r = b - sum_p V_p g_a (the system's right-hand side) into rhs when
  // asked, and R = b - sum_p V_p G^_a = r - L xi (its residual at this xi: the divergence-theorem defect of G^,
  // what the mechanical patch test sees). The frames are computed by the first call.
  const auto defectAt = [&](bool newFrames, mv_t& Rout, bool withRhs) {
    gatherXi();
    std::vector<double>& a8 = w.a8;
    a8.assign(8 * static_cast<std::size_t>(nl), 0.0);
    correctedPass(d, c, q8.data(), newFrames, frames_, gradients_.data(), a8.data());
    {
      auto v = acc.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < nl; ++a)
        for (int k = 0; k < 3; ++k) {
          v(a, k) = a8[8 * static_cast<std::size_t>(a) + k];
          v(a, 3 + k) = a8[8 * static_cast<std::size_t>(a) + 4 + k];
        }
    }
    sums.putScalar(0.0);
    sums.doExport(acc, *d.nodeImporter, Tpetra::ADD);
    auto sv = sums.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto r = Rout.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO a = 0; a < no; ++a)
      for (int k = 0; k < 3; ++k) r(a, k) = -sv(a, k);
    for (std::size_t s = 0; s < d.surfaceNode.size(); ++s)
      for (int k = 0; k < 3; ++k) r(d.surfaceNode[s], k) += d.surfaceAreaVector[3 * s + k];
    if (withRhs) {
      auto b = rhs.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < no; ++a)
        for (int k = 0; k < 3; ++k) b(a, k) = -sv(a, 3 + k);
      for (std::size_t s = 0; s < d.surfaceNode.size(); ++s)
        for (int k = 0; k < 3; ++k) b(d.surfaceNode[s], k) += d.surfaceAreaVector[3 * s + k];
    }
  };
  defectAt(true, R, true);
  // L's null space holds the linear fields of each connected component of the supports (each body, until
  // bodies touch), so L xi = r needs r orthogonal to 1, x, y, z on each (per column). That holds exactly when the
  // area vectors b_a close each body's current surface; once nodes have moved, b_a carried along by a transform
  // closes it only approximately, and CG would chase the inconsistent part into a huge xi. Remove it, per
  // component, from r and from R (L xi has none): a no-op, to round-off, on a consistent r. (Once over all
  // nodes, two bodies far apart left each other's inconsistent part and CG diverged at the first step.)
  if (order > 0) {
    // The direction d = x_ext - x into Xd, the defect at x_ext into Re; then x + t d, R + t (Re - R).
    if (!w.Xd) w.Xd = Teuchos::rcp(new mv_t(d.ownedNodeMap, 3)), w.Re = Teuchos::rcp(new mv_t(d.ownedNodeMap, 3));
    mv_t &Xd = *w.Xd, &Re = *w.Re;
    {
      auto dv = Xd.getLocalViewHost(Tpetra::Access::OverwriteAll);
      const double *x0 = warm_.x.data(), *x1 = history_.x1.data(), *x2 = history_.x2.data();
      for (LO a = 0; a < no; ++a)
        for (int k = 0; k < 3; ++k) {
          const std::size_t i = 3 * static_cast<std::size_t>(a) + k;
          dv(a, k) = order == 1 ? x0[i] - x1[i] : 2.0 * x0[i] - 3.0 * x1[i] + x2[i];
        }
    }
    // d's linear part on each component is in L's null space now, but not after the nodes have moved (unless
    // rigidly): extrapolated, it grew step by step into the plain start's defect (6e5 on c_momentum). Without it
    // the start differs from x + d by a null field only.
    removeComponentPolynomials(d, comps, X, Xd, 1);
    Xs.update(1.0, Xd, 1.0);
    defectAt(false, Re, false);
    removeComponentPolynomials(d, comps, X, {&rhs, &R, &Re}, 1);
    Re.update(-1.0, R, 1.0);  // Re - R
    Teuchos::Array<double> num(3), den(3);
    R.dot(Re, num());
    Re.dot(Re, den());
    for (int k = 0; k < 3; ++k) {
      const double t = den[k] > 0 ? std::min(1.0, std::max(0.0, -num[k] / den[k])) : 0.0;
      Xs.getVectorNonConst(k)->update(t - 1.0, *Xd.getVector(k), 1.0);  // Xs = x + d  ->  x + t d
      R.getVectorNonConst(k)->update(t, *Re.getVector(k), 1.0);
    }
  } else {
    removeComponentPolynomials(d, comps, X, {&rhs, &R}, 1);
  }
  Teuchos::Array<double> bn(3);
  rhs.norm2(bn());
  SymmetricCorrectionStats st;
  st.initialResidual = worstRelative(R, bn);
  st.finalResidual = st.initialResidual;
  // Re-solve (to the tolerance) only when the defect of the xi we have exceeds the reuse tolerance.
  if (st.initialResidual > reuseTolerance_) {
    st.solved = true;
    mv_t &invDiag = *w.invDiag, &dOv = *w.dOv;
    {
      std::vector<double>& dg = w.dg;
      dg.assign(static_cast<std::size_t>(nl), 0.0);
      diagonalOfL(d, c, frames_, dg.data());
      auto v = dOv.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < nl; ++a) v(a, 0) = dg[static_cast<std::size_t>(a)];
    }
    invDiag.putScalar(0.0);
    invDiag.doExport(dOv, *d.nodeImporter, Tpetra::ADD);
    {
      // A node whose diagonal (almost) vanishes is (almost) in the null space: Jacobi leaves it alone.
      auto di = invDiag.getLocalViewHost(Tpetra::Access::ReadWrite);
      double dmax = 0, gmax = 0;
      for (LO a = 0; a < no; ++a) dmax = std::max(dmax, di(a, 0));
      Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, dmax, Teuchos::outArg(gmax));
      for (LO a = 0; a < no; ++a) di(a, 0) = di(a, 0) > 1e-10 * gmax ? 1.0 / di(a, 0) : 0.0;
    }
    // The coarse level is a preconditioner only: it is kept across solves (the nodes move little between them)
    // and rebuilt when CG's convergence rate per iteration fell below half of what it was on the first solve
    // with it. (Each build costs about a solve's worth of CG iterations.)
    const bool useCoarse = twoLevel_;
    if (useCoarse && (!coarse_ || (coarseStale_ && !replay))) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!coarse_) coarse_ = std::make_unique<LinearAggregationCoarseSpace>();
      coarse_->build(d, c, frames_.xbar.data(), frames_.cinv.data(), cellFactor_, maxAggregates_);
      st.coarseSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      st.coarseBuilt = true;
      coarseRate_ = 0;
      coarseStale_ = false;
      ++coarseVersion_;
    }
    if (useCoarse) st.aggregates = coarse_->numAggregates();
    std::vector<double>&xs = w.xs, &ys = w.ys;
    xs.clear();  // applyL fills in the positions at its first call
    mv_t& Yov = *w.Yov;
    double rel = 0;
    st.iterations = columnCg([&](const mv_t& P, mv_t& Y) { applyL(d, c, frames_, P, ov2, Yov, Y, xs, ys); },
                             [&](const mv_t& Rc, mv_t& Z) {
                               for (int k = 0; k < 3; ++k)
                                 Z.getVectorNonConst(k)->elementWiseMultiply(1.0, *invDiag.getVector(0), *Rc.getVector(k), 0.0);
                               if (useCoarse) coarse_->apply(Rc, Z);
                             },
                             Xs, R, bn, tolerance_, maxIterations_, rel);
    st.finalResidual = rel;
    // With the extrapolated start, judge only solves of at least 5 iterations: most take 1-3 from it, whose rate
    // says nothing (the first iterations gain least), and they rebuilt the coarse level 24 times in the static
    // droplet's 529 steps (25 on 2 ranks, which broke its rank agreement; 1 from the last xi).
    if (useCoarse && !replay && st.iterations >= (extrapolation_ > 0 ? 5 : 1) && rel > 0) {
      const double rate = std::log(st.initialResidual / rel) / st.iterations;  // log reduction per iteration
      if (coarseRate_ == 0) {
        coarseRate_ = rate;
        ++coarseVersion_;
      } else if (rate < 0.5 * coarseRate_) {
        coarseStale_ = true;
        ++coarseVersion_;
      }
    }
    // G^ = g + N [(xi_a - xibar_p) - E_p^T C_p^-1 (x_a - xbar_p)] with the new xi, on the frames of the first pass.
    gatherXi();
    correctedPass(d, c, q8.data(), false, frames_, gradients_.data(), nullptr);
  }
  if (!st.solved && order > 0) {  // G^ of the pass is that of x_ext: form it at x + t d
    gatherXi();
    correctedPass(d, c, q8.data(), false, frames_, gradients_.data(), nullptr);
  }
  st.converged = st.finalResidual <= (st.solved ? tolerance_ : reuseTolerance_);
  // The history counts the solves in a row, and a difference of two xi is one step's change only if both solved:
  // order k needs k + 1 solves in a row (a staircase of reuses and solves extrapolates to overshoots).
  if (sameNodes && sameComponents && st.solved) {
    history_.x2.swap(history_.x1);
    history_.x1 = warm_.x;
    history_.count = std::min(history_.count + 1, 3);
  } else {
    history_ = XiHistory{};
  }
  history_.components = comps.count;
  warm_.save(d.nodeGid, no, Xs);
  return st;
}

}  // namespace hotm
