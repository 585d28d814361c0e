#include "thermal/Hotm_IntegrationCorrection.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "discretization/Hotm_SupportComponents.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_ColumnCg.hpp"

namespace hotm {

namespace {

// Y = (M_L - M_C) X on the owned map, three columns: per point, y_a += V_p N_a (x_a - xbar_p). The point loop
// runs on node-interleaved copies (x, y, z of a node in one cache line; the multivector keeps its columns apart).
void applyLaplacian(const LocalDiscretization& d, const MeshfreeConnectivity& c, const mv_t& X, mv_t& Xov, mv_t& Yov,
                    mv_t& Y, std::vector<double>& xs, std::vector<double>& ys) {
  Xov.doImport(X, *d.nodeImporter, Tpetra::INSERT);
  {
    auto x = Xov.getLocalViewHost(Tpetra::Access::ReadOnly);
    const std::size_t nl = x.extent(0);
    xs.resize(3 * nl);
    ys.assign(3 * nl, 0.0);
    for (std::size_t a = 0; a < nl; ++a)
      for (int k = 0; k < 3; ++k) xs[3 * a + k] = x(a, k);
  }
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  for (std::size_t p = 0; p < c.numPoints(); ++p) {
    double xb0 = 0, xb1 = 0, xb2 = 0;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double* xa = &xs[3 * static_cast<std::size_t>(nodes[e])];
      xb0 += N[e] * xa[0];
      xb1 += N[e] * xa[1];
      xb2 += N[e] * xa[2];
    }
    const double V = d.mpVolume[p];
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = 3 * static_cast<std::size_t>(nodes[e]);
      const double s = V * N[e];
      ys[a] += s * (xs[a] - xb0);
      ys[a + 1] += s * (xs[a + 1] - xb1);
      ys[a + 2] += s * (xs[a + 2] - xb2);
    }
  }
  sumIntoOwners(ys, 3, Yov, Y, *d.nodeImporter);
}

}  // namespace

IntegrationCorrectionStats IntegrationCorrection::compute(const LocalDiscretization& d, const MeshfreeConnectivity& c) {
  const LO no = d.numOwnedNodes, nl = d.numOverlapNodes();
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* G = c.gradient().data();
  mv_t rhs(d.ownedNodeMap, 3), X(d.ownedNodeMap, 3), R(d.ownedNodeMap, 3),
      AP(d.ownedNodeMap, 3), invDiag(d.ownedNodeMap, 1);
  mv_t ov(d.overlapNodeMap, 3), ov2(d.overlapNodeMap, 3), dOv(d.overlapNodeMap, 1);
  // r = b - sum_p V_p grad N_a(x_p), and the diagonal sum_p V_p N_a (1 - N_a).
  {
    auto r = ov.getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto dg = dOv.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO a = 0; a < nl; ++a) {
      dg(a, 0) = 0.0;
      for (int k = 0; k < 3; ++k) r(a, k) = 0.0;
    }
    for (std::size_t p = 0; p < np; ++p) {
      const double V = d.mpVolume[p];
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        for (int k = 0; k < 3; ++k) r(nodes[e], k) -= V * G[3 * e + k];
        dg(nodes[e], 0) += V * N[e] * (1.0 - N[e]);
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
    auto di = invDiag.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (LO a = 0; a < no; ++a) di(a, 0) = di(a, 0) > 0 ? 1.0 / di(a, 0) : 0.0;  // a node no point sees: left alone
  }
  // The Laplacian's null space holds the constants of each connected component of the supports (each body,
  // until bodies touch), so r must sum to zero per component and column: it does when the area vectors close
  // each body's surface; area vectors moved with the nodes (mechanics) close it only approximately, and CG then
  // diverged (|r - L xi| ~ 1e10). Remove each component's mean: a no-op, to round-off, on a consistent r.
  removeComponentPolynomials(d, supportComponents(d, c), c.nodePositions().data(), rhs, 0);
  // Warm start from the last solution when the owned nodes are the same.
  warm_.restore(d.nodeGid, no, X);
  Teuchos::Array<double> bn(3);
  std::vector<double> xs, ys;  // interleaved scratch of applyLaplacian
  rhs.norm2(bn());
  stats_ = IntegrationCorrectionStats();
  stats_.initialDefect = std::max({bn[0], bn[1], bn[2]});
  applyLaplacian(d, c, X, ov, ov2, AP, xs, ys);
  R.update(1.0, rhs, -1.0, AP, 0.0);
  // The coarse level only if CG has work to do: a warm start after a small motion often meets the tolerance
  // already (its set-up costs about four CG iterations at 211k nodes: 1.2 s, 5.6 core-us per node, per connectivity).
  const bool useCoarse = twoLevel_ && worstRelative(R, bn) > tolerance_;
  if (useCoarse) {
    const auto t0 = std::chrono::steady_clock::now();
    coarse_.build(d, c, cellFactor_, 8000);
    stats_.coarseSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats_.aggregates = coarse_.numAggregates();
  }
  double rel = 0;
  const int it = columnCg([&](const mv_t& P, mv_t& Y) { applyLaplacian(d, c, P, ov, ov2, Y, xs, ys); },
                          [&](const mv_t& Rc, mv_t& Z) {
                            for (int k = 0; k < 3; ++k)
                              Z.getVectorNonConst(k)->elementWiseMultiply(1.0, *invDiag.getVector(0), *Rc.getVector(k), 0.0);
                            if (useCoarse) coarse_.apply(Rc, Z);
                          },
                          X, R, bn, tolerance_, maxIterations_, rel);
  stats_.iterations = it;
  stats_.finalResidual = rel;
  stats_.converged = rel <= tolerance_;
  warm_.save(d.nodeGid, no, X);
  ov.doImport(X, *d.nodeImporter, Tpetra::INSERT);
  {
    auto x = ov.getLocalViewHost(Tpetra::Access::ReadOnly);
    xi_.resize(3 * static_cast<std::size_t>(nl));
    for (LO a = 0; a < nl; ++a)
      for (int k = 0; k < 3; ++k) xi_[3 * static_cast<std::size_t>(a) + k] = x(a, k);
  }
  xibar_.assign(3 * np, 0.0);
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      for (int k = 0; k < 3; ++k) xibar_[3 * p + k] += N[e] * xi_[3 * static_cast<std::size_t>(nodes[e]) + k];
  return stats_;
}

void correctedGradients(const std::int64_t* off, std::size_t np, const LO* nodes, const double* N, const double* G,
                        const double* xi, const double* xibar, double* out) {
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      for (int k = 0; k < 3; ++k)
        out[3 * e + k] = G[3 * e + k] + N[e] * (xi[3 * static_cast<std::size_t>(nodes[e]) + k] - xibar[3 * p + k]);
}

}  // namespace hotm
