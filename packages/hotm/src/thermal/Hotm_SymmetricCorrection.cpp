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

// Per point: xbar_p (3) and C_p^-1 (9, row-major).
struct PointFrames {
  std::vector<double> xbar, cinv;
};

PointFrames pointFrames(const MeshfreeConnectivity& c) {
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* X = c.nodePositions().data();
  PointFrames f;
  f.xbar.assign(3 * np, 0.0);
  f.cinv.assign(9 * np, 0.0);
  for (std::size_t p = 0; p < np; ++p) {
    Eigen::Vector3d xb = Eigen::Vector3d::Zero();
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) xb += N[e] * Eigen::Vector3d(X + 3 * static_cast<std::size_t>(nodes[e]));
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const Eigen::Vector3d dx = Eigen::Vector3d(X + 3 * static_cast<std::size_t>(nodes[e])) - xb;
      C += N[e] * dx * dx.transpose();
    }
    // An LME support spans 3D (the point lies inside the hull of its nodes), so C is positive definite.
    const Eigen::Matrix3d Ci = C.inverse();
    for (int k = 0; k < 3; ++k) f.xbar[3 * p + k] = xb[k];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f.cinv[9 * p + 3 * i + j] = Ci(i, j);
  }
  return f;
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
// The same with AVX2 and FMA: a node's three components (and its position) are one 4-wide vector.
__attribute__((target("avx2,fma"))) void pointLoopsAvx2(const LocalDiscretization& d, const MeshfreeConnectivity& c,
                                                        const PointFrames& f, const double* q8, double* y4) {
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  for (std::size_t p = 0; p < c.numPoints(); ++p) {
    const double* xb = &f.xbar[3 * p];
    const __m256d xbv = _mm256_set_pd(0.0, xb[2], xb[1], xb[0]);
    __m256d ub = _mm256_setzero_pd(), E0 = ub, E1 = ub, E2 = ub;  // E_i: row i (direction), lanes the components
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double* q = q8 + 8 * static_cast<std::size_t>(nodes[e]);
      const __m256d u = _mm256_loadu_pd(q);
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(q + 4), xbv);
      const __m256d nu = _mm256_mul_pd(_mm256_set1_pd(N[e]), u);
      ub = _mm256_add_pd(ub, nu);
      E0 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x00), nu, E0);
      E1 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0x55), nu, E1);
      E2 = _mm256_fmadd_pd(_mm256_permute4x64_pd(dx, 0xAA), nu, E2);
    }
    const double* Ci = &f.cinv[9 * p];
    // CE_i = sum_j Ci[i][j] E_j (row i of C^-1 E).
    const __m256d CE0 = _mm256_fmadd_pd(_mm256_set1_pd(Ci[0]), E0, _mm256_fmadd_pd(_mm256_set1_pd(Ci[1]), E1, _mm256_mul_pd(_mm256_set1_pd(Ci[2]), E2)));
    const __m256d CE1 = _mm256_fmadd_pd(_mm256_set1_pd(Ci[3]), E0, _mm256_fmadd_pd(_mm256_set1_pd(Ci[4]), E1, _mm256_mul_pd(_mm256_set1_pd(Ci[5]), E2)));
    const __m256d CE2 = _mm256_fmadd_pd(_mm256_set1_pd(Ci[6]), E0, _mm256_fmadd_pd(_mm256_set1_pd(Ci[7]), E1, _mm256_mul_pd(_mm256_set1_pd(Ci[8]), E2)));
    const double V = d.mpVolume[p];
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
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
                                         int maxAggregates)
    : tolerance_(tolerance), maxIterations_(maxIterations), twoLevel_(twoLevel), cellFactor_(cellFactor),
      maxAggregates_(maxAggregates) {}

SymmetricCorrection::~SymmetricCorrection() = default;

SymmetricCorrectionStats SymmetricCorrection::compute(const LocalDiscretization& d, const MeshfreeConnectivity& c) {
  const LO no = d.numOwnedNodes, nl = d.numOverlapNodes();
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* G = c.gradient().data();
  const double* X = c.nodePositions().data();
  const PointFrames f = pointFrames(c);
  mv_t rhs(d.ownedNodeMap, 3), Xs(d.ownedNodeMap, 3), R(d.ownedNodeMap, 3),
      AP(d.ownedNodeMap, 3), invDiag(d.ownedNodeMap, 1);
  mv_t ov(d.overlapNodeMap, 3), ov2(d.overlapNodeMap, 3), dOv(d.overlapNodeMap, 1);
  // r = b - sum_p V_p g_a(x_p), and the diagonal of L.
  {
    auto r = ov.getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto dg = dOv.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO a = 0; a < nl; ++a) {
      dg(a, 0) = 0.0;
      for (int k = 0; k < 3; ++k) r(a, k) = 0.0;
    }
    for (std::size_t p = 0; p < np; ++p) {
      const double V = d.mpVolume[p];
      const double* xb = &f.xbar[3 * p];
      const double* Ci = &f.cinv[9 * p];
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        const std::size_t a = static_cast<std::size_t>(nodes[e]);
        for (int k = 0; k < 3; ++k) r(nodes[e], k) -= V * G[3 * e + k];
        const double dx[3] = {X[3 * a] - xb[0], X[3 * a + 1] - xb[1], X[3 * a + 2] - xb[2]};
        double q = 0;
        for (int i = 0; i < 3; ++i) q += dx[i] * (Ci[3 * i] * dx[0] + Ci[3 * i + 1] * dx[1] + Ci[3 * i + 2] * dx[2]);
        dg(nodes[e], 0) += V * N[e] * (1.0 - N[e] - N[e] * q);
      }
    }
  }
  rhs.putScalar(0.0);
  rhs.doExport(ov, *d.nodeImporter, Tpetra::ADD);
  invDiag.putScalar(0.0);
  invDiag.doExport(dOv, *d.nodeImporter, Tpetra::ADD);
  {
    auto b = rhs.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (std::size_t s = 0; s < d.surfaceNode.size(); ++s)
      for (int k = 0; k < 3; ++k) b(d.surfaceNode[s], k) += d.surfaceAreaVector[3 * s + k];
    // A node whose diagonal (almost) vanishes is (almost) in the null space: Jacobi leaves it alone.
    auto di = invDiag.getLocalViewHost(Tpetra::Access::ReadWrite);
    double dmax = 0, gmax = 0;
    for (LO a = 0; a < no; ++a) dmax = std::max(dmax, di(a, 0));
    Teuchos::reduceAll(*d.ownedNodeMap->getComm(), Teuchos::REDUCE_MAX, dmax, Teuchos::outArg(gmax));
    for (LO a = 0; a < no; ++a) di(a, 0) = di(a, 0) > 1e-10 * gmax ? 1.0 / di(a, 0) : 0.0;
  }
  // L's null space holds the linear fields of each connected component of the supports (each body, until
  // bodies touch), so L xi = r needs r orthogonal to 1, x, y, z on each (per column). That holds exactly when the
  // area vectors b_a close each body's current surface; once nodes have moved, b_a carried along by a transform
  // closes it only approximately, and CG would chase the inconsistent part into a huge xi. Remove it, per
  // component: a no-op, to round-off, on a consistent r. (Once over all nodes, two bodies far apart left each
  // other's inconsistent part and CG diverged at the first step.)
  removeComponentPolynomials(d, supportComponents(d, c), X, rhs, 1);
  warm_.restore(d.nodeGid, no, Xs);
  Teuchos::Array<double> bn(3);
  std::vector<double> xs, ys;
  rhs.norm2(bn());
  SymmetricCorrectionStats st;
  applyL(d, c, f, Xs, ov, ov2, AP, xs, ys);
  R.update(1.0, rhs, -1.0, AP, 0.0);
  // The coarse level only if CG has work to do (a warm start after a small motion may meet the tolerance).
  const bool useCoarse = twoLevel_ && worstRelative(R, bn) > tolerance_;
  if (useCoarse) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!coarse_) coarse_ = std::make_unique<LinearAggregationCoarseSpace>();
    coarse_->build(d, c, f.xbar.data(), f.cinv.data(), cellFactor_, maxAggregates_);
    st.coarseSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.aggregates = coarse_->numAggregates();
  }
  double rel = 0;
  const int it = columnCg([&](const mv_t& P, mv_t& Y) { applyL(d, c, f, P, ov, ov2, Y, xs, ys); },
                          [&](const mv_t& Rc, mv_t& Z) {
                            for (int k = 0; k < 3; ++k)
                              Z.getVectorNonConst(k)->elementWiseMultiply(1.0, *invDiag.getVector(0), *Rc.getVector(k), 0.0);
                            if (useCoarse) coarse_->apply(Rc, Z);
                          },
                          Xs, R, bn, tolerance_, maxIterations_, rel);
  st.iterations = it;
  st.finalResidual = rel;
  st.converged = rel <= tolerance_;
  warm_.save(d.nodeGid, no, Xs);
  // G^ = g + N [(xi_a - xibar_p) - E_p^T C_p^-1 (x_a - xbar_p)].
  ov.doImport(Xs, *d.nodeImporter, Tpetra::INSERT);
  std::vector<double> xiv(3 * static_cast<std::size_t>(nl));  // plain copy: the loop below reads it per entry
  {
    auto x = ov.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < nl; ++a)
      for (int k = 0; k < 3; ++k) xiv[3 * static_cast<std::size_t>(a) + k] = x(a, k);
  }
  reserveHuge(gradients_, c.gradient().size());  // first touched below: huge pages fault 7 times cheaper
  gradients_.resize(c.gradient().size());
  for (std::size_t p = 0; p < np; ++p) {
    const double* xb = &f.xbar[3 * p];
    const double* Ci = &f.cinv[9 * p];
    // One pass: xibar and E = sum N dx xi^T - (sum N dx) xibar^T (sum N dx vanishes up to round-off).
    double xib[3] = {0, 0, 0}, ndx[3] = {0, 0, 0}, E[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // E[dir][component]
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double* u = &xiv[3 * a];
      const double dx[3] = {N[e] * (X[3 * a] - xb[0]), N[e] * (X[3 * a + 1] - xb[1]), N[e] * (X[3 * a + 2] - xb[2])};
      for (int k = 0; k < 3; ++k) {
        xib[k] += N[e] * u[k];
        ndx[k] += dx[k];
        for (int i = 0; i < 3; ++i) E[i][k] += dx[i] * u[k];
      }
    }
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) E[i][k] -= ndx[i] * xib[k];
    double M[3][3];  // M = E^T C^-1: M[component][dir]
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) M[k][j] = E[0][k] * Ci[j] + E[1][k] * Ci[3 + j] + E[2][k] * Ci[6 + j];
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = static_cast<std::size_t>(nodes[e]);
      const double* u = &xiv[3 * a];
      const double dx[3] = {X[3 * a] - xb[0], X[3 * a + 1] - xb[1], X[3 * a + 2] - xb[2]};
      for (int k = 0; k < 3; ++k)
        gradients_[3 * e + k] = G[3 * e + k] + N[e] * (u[k] - xib[k] - (M[k][0] * dx[0] + M[k][1] * dx[1] + M[k][2] * dx[2]));
    }
  }
  return st;
}

}  // namespace hotm
